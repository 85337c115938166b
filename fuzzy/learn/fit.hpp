#pragma once
// Fitting the controller: the structure's rules (fuzzy/learn/structure.hpp:
// Wang–Mendel on the training split, or a fixed grid whose conclusions the
// structure sets), then, if asked, tuning of the membership functions (every
// input term's and every output term's centre) with the project's DE to cut
// the error on the training split; the held-back cases measure both.
//
// Wang–Mendel's partitions: each input N triangles on [q, 1 - q] quantiles of its training
// values, shoulders at the ends (values beyond saturate); each output N
// symmetric triangles on [min, max] of its training values (steer symmetric
// about 0, so an odd N has a "straight" term centred on 0; brake from 0), in
// a range widened by 2.5 term spacings so that a lone rule's centroid is its
// term's centre and the end terms reach the data's extremes. Empty rule cells:
// where no rule fires, steer 0 (straight) and brake 0 — never NaN.
//
// Tuning genes: one per term centre, each moving that centre within ±0.4 of
// the baseline spacing (so centres stay ordered); the baseline (all 0.5) is a
// seeded member, and DE's replacement is greedy, so tuning never ends worse on
// the training split than the untuned rules. The rules themselves (which term
// each cell concludes) stay those the structure made.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/controller/cascade_law.hpp"
#include "fuzzy/engine/engine.hpp"
#include "fuzzy/learn/term_layout.hpp"
#include "fuzzy/learn/training_set.hpp"

namespace swerve::fuzzy {

// How the rules are made (`swerve fit --structure`; the registry and what
// each one does: structure.hpp).
enum class FitStructure { labels, wang_mendel, cascade };
std::string_view to_string(FitStructure s);
// InputError naming `where` and the names there are.
FitStructure parse_fit_structure(std::string_view name, std::string_view where);
std::string fit_structure_names();  // "labels, wang-mendel, ..."

struct FitOptions {
  FitStructure structure = FitStructure::labels;
  // The features the rulebase reads (indices into feature_names, in this
  // order); empty: default_fit_inputs().
  std::vector<std::size_t> inputs;
  // Outputs steer_fraction/brake_fraction (fractions of output_scales) instead of steer_rad/brake_n.
  bool fraction_outputs = true;
  // cascade, labels: inputs must be grid_fit_inputs(structure) and the outputs
  // fractions; the cascade law (labels: the prior) given, otherwise the
  // defaults with track_limit fitted.
  std::optional<CascadeLaw> cascade_law;
  // labels: a cell whose labels weigh less than this (in samples) takes the nearest labelled cell of its
  // brake_ratio term, and the prior only where that term has none (fuzzy/controller/label_surface.hpp).
  double label_min_weight = 2.0;
  std::size_t terms = 5;              // per variable, >= 2
  double range_quantile = 0.01;       // inputs' partitions span [q, 1 - q] of the training values
  std::size_t tune_generations = 30;  // 0: Wang–Mendel only
  std::size_t tune_population = 20;
  std::size_t tune_samples = 4000;  // training samples the tuning fitness uses (evenly strided)
  std::uint64_t seed = 1;
  std::string engine_name = "swerve_fuzzy";
};

struct ErrorFigures {
  std::size_t samples = 0;
  double rmse_steer_rad = 0.0;
  double rmse_brake_n = 0.0;
  double coverage = 0.0;  // fraction of samples for which some rule fires
};

struct FitReport {
  std::size_t training_cases = 0, heldout_cases = 0;
  std::size_t training_samples = 0, heldout_samples = 0;
  std::size_t rule_count = 0;
  FitStructure structure = FitStructure::labels;
  CascadeLaw cascade_law;  // cascade: the law the rules say; labels: the prior
  // labels: how each rule's conclusion was set; rules_from_nearest of the
  // rules_from_labels took the nearest labelled cell's (fuzzy/controller/label_surface.hpp)
  std::size_t rules_from_labels = 0, rules_from_nearest = 0, rules_from_prior = 0;
  bool cascade_law_given = false;                  // the law came from the options
  bool track_limit_fitted = false;                 // its track_limit came from the samples (else given, or the default)
  ErrorFigures untuned_training, untuned_heldout;  // the structure's rules before any tuning
  ErrorFigures tuned_training, tuned_heldout;      // after tuning
  double untuned_fitness = 0.0, tuned_fitness = 0.0;  // the tuning objective (normalised RMSE sum)
  std::size_t tune_generations = 0, tune_evaluations = 0;
  double rules_cpu_s = 0.0, tune_cpu_s = 0.0;  // process CPU time (all threads): making the rules, tuning
  double rules_wall_s = 0.0, tune_wall_s = 0.0;
};

struct FitResult {
  Engine untuned;  // the structure's rules on the even terms
  Engine engine;   // tuned (== untuned's numbers when tune_generations == 0)
  FitReport report;
  // What further tuning starts from: engine == build_engine(layout, rules, genes).
  TermLayout layout;
  Engine rules;
  std::vector<double> genes;
};

// The features a fit uses unless told otherwise.
std::vector<std::size_t> default_fit_inputs();

// The feature indices of a fixed-grid structure's inputs (cascade: cascade_inputs;
// labels: label_inputs), and their names as a list.
std::vector<std::size_t> grid_fit_inputs(FitStructure s);
std::string grid_input_list(FitStructure s);

// "a,b,c" -> feature indices; InputError naming `option` for an unknown or repeated name.
std::vector<std::size_t> parse_fit_inputs(std::string_view list, std::string_view option);

// InputError when the training split is empty or the options are invalid.
FitResult fit_controller(const TrainingSet& set, const FitOptions& options);

// RMSE and coverage of `engine` over the samples with mask[i] == want
// (an empty mask selects all samples). The engine's inputs are matched to
// the features by name.
ErrorFigures evaluate_engine(const Engine& engine, const TrainingSet& set, std::span<const std::uint8_t> mask,
                             std::uint8_t want);

}  // namespace swerve::fuzzy
