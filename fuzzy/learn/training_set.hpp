#pragma once
// The training set of `swerve fit`: (features, outputs) samples taken from the
// successful cases of a swerve dataset (schema/dataset.md), side-normalised
// to a left evasion (fuzzy/controller/features.hpp), with a held-back split by case.
//
// Sampling: every `sample_interval_s` along each successful case's stored
// trajectory (the best member's reference run), from t = 0 until the car has
// stopped (vx < 0.5 m/s) or passed the obstacle and settled in its lane (|y|
// and |dY/dt| within the dataset's own settle thresholds from then on), plus
// `settled_tail_s`, so the long still or straight tail of a horizon does not
// swamp the manoeuvre.
//
// Stored as HDF5 (schema "swerve-training-set", see write_training_set)
// beside the rulebase, so a fit can be repeated from the file alone.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "fuzzy/controller/features.hpp"

namespace swerve::fuzzy {

inline constexpr const char* training_set_schema_name = "swerve-training-set";
// The version written; read_training_set reads only this one and refuses any
// other (refit from the dataset). The layout: fuzzy/README.md.
inline constexpr std::int64_t training_set_schema_version = 6;

// Where a sample's label came from.
enum class SampleSource : std::uint8_t {
  trajectory = 0,  // a point of an optimal trajectory of the source dataset
  resolved = 1,    // a state a controller visited, solved again from there (DAgger)
};

struct TrainingOptions {
  double sample_interval_s = 0.05;
  double settled_tail_s = 1.0;
  double heldout_fraction = 0.2;  // of the successful cases, by case
  std::uint64_t seed = 1;
};

// One sample, as add() appends it to a TrainingSet's per-sample columns.
struct TrainingSample {
  Features features{};
  double steer_rad = 0.0;  // side-normalised, as the features
  double brake_n = 0.0;
  double demand = 0.0;        // the lateral-acceleration demand over mu g its plan says (fuzzy/learn/demand_label.hpp)
  double push_brake_n = 0.0;  // its plan's mean brake over the same push
  OutputScales scales;        // what the fractions are fractions of
  std::uint64_t case_index = 0;
  bool heldout = false;
  double time_s = 0.0;
  std::uint64_t iteration = 0;
  SampleSource source = SampleSource::trajectory;
  double weight = 1.0;
};

struct TrainingSet {
  // Per sample (row-major count x feature_count / output_count).
  std::vector<double> features;
  std::vector<double> outputs;
  std::vector<double> output_scales;  // count x 2: output_scales() of the sample (steer rad, brake N)
  // The labels of the labels structure (next_push_labels() of the sample's plan).
  std::vector<double> demand;
  std::vector<double> push_brake_n;
  std::vector<std::uint64_t> case_index;
  std::vector<std::uint8_t> heldout;     // 1: sample of a held-back case
  std::vector<double> time_s;            // where in its case the sample was taken: bookkeeping, NOT an input
  std::vector<std::uint64_t> iteration;  // 0: the source dataset's; k: labelled by DAgger iteration k
  std::vector<std::uint8_t> source;      // SampleSource
  // How much the sample counts in a fit that weighs samples (the labels
  // structure): 1 for a trajectory point (0.05 s of trajectory); a DAgger
  // label stands for more of its run (fuzzy/learn/dagger.hpp).
  std::vector<double> weight;
  // Per successful case, in case order.
  std::vector<std::uint64_t> cases;
  std::vector<std::uint8_t> case_side;  // 0 left, 1 right (the solution's side)
  std::vector<std::uint8_t> case_heldout;
  // Provenance.
  std::string source_file, source_grid_name, source_swerve_commit;
  std::uint64_t source_case_count = 0;  // cases in the dataset, successful or not
  TrainingOptions options;

  std::size_t count() const { return case_index.size(); }
  void add(const TrainingSample& sample);
};

// The held-back split: which of `cases` are held back, deterministic in
// (seed, case index) only, so it does not depend on the order or on which
// other cases are present. round(fraction * n) cases, at least one when
// fraction > 0 and n >= 2, never all of them.
std::vector<std::uint8_t> heldout_split(std::span<const std::uint64_t> cases, double fraction, std::uint64_t seed);

// Which way a solved trajectory evades: the sign of its largest excursion
// from the ego lane centre (left on zero).
Side solution_side(std::span<const double> y_m, double lane_centre_y_m);

// Reads a swerve dataset. InputError ("FILE: ...") for a file that is not
// HDF5, not a swerve dataset, lacks a table or column, or has no successful case.
TrainingSet extract_training_set(const std::filesystem::path& dataset, const TrainingOptions& options);

// The case indices of the k-th set appended by append_training_set start at
// k x this (a grid has far fewer cases).
inline constexpr std::uint64_t appended_case_stride = std::uint64_t{1} << 40;

// `more`'s samples and cases appended to `set` as the k-th (k >= 1) set
// appended, its case indices moved up by k x appended_case_stride so that no
// case of one is taken for a case of the other (`swerve fit --also`: the same
// grid solved with other actuators labels the states those lead to). The
// provenance of `set` names both sources; its options stay `set`'s.
void append_training_set(TrainingSet& set, const TrainingSet& more, std::size_t k);

// True if the file's root says it is a training set (else it should be a dataset).
bool is_training_set_file(const std::filesystem::path& file);

// HDF5 layout:
//   /@schema = "swerve-training-set", /@schema_version, /@feature_names, /@feature_units,
//   /@output_names, /@output_units, /@side_rule, /@source_*, /@sample_interval_s,
//   /@settled_tail_s, /@heldout_fraction, /@seed
//   /features  (count x feature_count, f64; per-column units in @units)   /outputs (count x 2)
//   /output_scales (count x 2: what steer_fraction and brake_fraction are fractions of)
//   /demand, /push_brake_n (what the sample's plan achieves over its next push: next_push_labels)
//   /case_index, /heldout, /time_s  (per sample)
//   /cases/case_index, /cases/side, /cases/heldout  (per successful case)
void write_training_set(const std::filesystem::path& file, const TrainingSet& set);
TrainingSet read_training_set(const std::filesystem::path& file);

}  // namespace swerve::fuzzy
