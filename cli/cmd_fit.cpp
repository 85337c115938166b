// swerve fit: a Mamdani controller fitted from a dataset's successful cases,
// written as FLL (and FIS/FCL), with the training set beside it.
#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/stop_signal.hpp"
#include "fuzzy/controller/cascade_law.hpp"
#include "fuzzy/io/exports.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/learn/closed_loop_tune.hpp"
#include "fuzzy/learn/dagger.hpp"
#include "fuzzy/learn/fit.hpp"
#include "fuzzy/learn/structure.hpp"
#include "fuzzy/learn/training_set.hpp"
#include "generator/io/atomic_file.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/sweep/progress.hpp"
#include "generator/sweep/selection.hpp"
#include "generator/util/cpu_time.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

namespace {

struct FitCliOptions {
  std::string input;
  std::vector<std::string> also;  // more datasets whose successful cases add samples
  std::string output;
  std::string formats = "fll";
  std::string c_real = "double";
  std::string inputs;  // empty: the default inputs
  std::string outputs = "fraction";
  std::string structure{to_string(fuzzy::FitOptions{}.structure)};
  std::string cascade_law;  // empty: the defaults, track_limit fitted
  bool tune_generations_given = false;
  std::size_t terms = 5;
  double heldout_fraction = 0.2;
  std::uint64_t seed = 1;
  std::size_t tune_generations = 30;
  std::size_t tune_population = 20;
  double sample_interval_s = 0.05;
  int threads = 0;
  bool json = false, quiet = false;
  std::string closed_loop_grid;  // empty: no closed-loop tuning
  std::string closed_loop_cases = "all";
  std::size_t closed_loop_generations = 20;
  std::size_t closed_loop_population = 20;
  bool closed_loop_rules = false;
  std::string dagger_grid;  // empty: no DAgger
  GridModelOption model;    // of the --dagger and --closed-loop-tune scenarios
  std::string dagger_dir;   // empty: OUTPUT.dagger/
  std::size_t iterations = fuzzy::DaggerOptions{}.iterations;
  std::size_t dagger_states = fuzzy::DaggerOptions{}.states_per_scenario;
  double dagger_label_weight = fuzzy::DaggerOptions{}.label_weight;
  double dagger_lookahead_s = fuzzy::DaggerOptions{}.label_lookahead_s;
  double dagger_trajectory_weight = fuzzy::DaggerOptions{}.trajectory_weight;
  double label_min_weight = fuzzy::FitOptions{}.label_min_weight;
  SensingRandomisation dagger_randomise;
};

std::vector<std::string> parse_formats(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string f; std::getline(ss, f, ',');) {
    if (!fuzzy::is_export_format(f)) {
      throw InputError(fmt::format("--formats: unknown format '{}' (give a comma-separated list of {})", f,
                                   fuzzy::export_format_list()));
    }
    if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
  }
  if (out.empty()) throw InputError("--formats: no format given");
  return out;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(fmt::format("{}: cannot write", file.string()));
}

nlohmann::ordered_json figures_json(const fuzzy::ErrorFigures& e) {
  return {{"samples", e.samples},
          {"rmse_steer_rad", e.rmse_steer_rad},
          {"rmse_brake_n", e.rmse_brake_n},
          {"coverage", e.coverage}};
}

void run(const FitCliOptions& o) {
  const std::vector<std::string> formats = parse_formats(o.formats);
  const fuzzy::CReal c_real = fuzzy::parse_c_real(o.c_real, "--c-real");
  const std::filesystem::path fll(o.output);
  if (fll.extension() != ".fll") throw InputError(fmt::format("-o {}: the rulebase file must end in .fll", o.output));
  if (o.threads < 0 || o.threads > 1024) throw InputError(fmt::format("--threads: must be 0-1024 (got {})", o.threads));
  if (!(o.heldout_fraction >= 0.0 && o.heldout_fraction < 1.0))
    throw InputError(fmt::format("--heldout-fraction: must be in [0, 1) (got {})", o.heldout_fraction));
  if (!(o.sample_interval_s > 0.0)) throw InputError("--sample-interval-s: must be > 0");
  check_writable_directory(fll.parent_path());
  // The closed-loop scenarios are read before any work, so a bad file fails fast.
  std::optional<Grid> tune_grid;
  if (!o.closed_loop_grid.empty()) {
    tune_grid = read_grid_file(o.closed_loop_grid);
    o.model.apply(*tune_grid);
    const auto picked = selected_cases(parse_case_selection(o.closed_loop_cases, "--closed-loop-cases"),
                                       tune_grid->cases.size(), "--closed-loop-cases");
    std::vector<CaseSpec> cases;
    for (std::size_t i : picked) cases.push_back(tune_grid->cases[i]);
    tune_grid->cases = std::move(cases);
  } else if (o.closed_loop_cases != "all") {
    throw InputError("--closed-loop-cases: needs --closed-loop-tune SCENARIOS.toml");
  }
  const bool from_training_set = fuzzy::is_training_set_file(o.input);
  for (const std::string& f : o.also) {
    if (!std::filesystem::exists(f)) throw InputError(fmt::format("--also: {}: no such file", f));
    if (fuzzy::is_training_set_file(f))
      throw InputError(fmt::format("--also: {} is a training set; give the dataset it came from", f));
  }
  if (!o.also.empty() && from_training_set)
    throw InputError(fmt::format(
        "--also: {} is a training set, which holds its datasets' samples already; give the datasets", o.input));
  std::optional<Grid> dagger_grid;
  fuzzy::DaggerOptions d;
  if (!o.dagger_grid.empty()) {
    dagger_grid = read_grid_file(o.dagger_grid);
    o.model.apply(*dagger_grid);
    d.iterations = o.iterations;
    d.states_per_scenario = o.dagger_states;
    d.label_weight = o.dagger_label_weight;
    d.label_lookahead_s = o.dagger_lookahead_s;
    d.trajectory_weight = o.dagger_trajectory_weight;
    d.randomise = o.dagger_randomise;
    fuzzy::validate(d);
    if (from_training_set)
      throw InputError(
          fmt::format("--dagger: {} is a training set; DAgger needs the dataset (its optimal manoeuvres "
                      "warm-start the labels)",
                      o.input));
    if (tune_grid) throw InputError("--dagger: not with --closed-loop-tune (DAgger keeps its best iteration itself)");
  }
  // Every output is staged first and committed only once all are written.
  std::vector<std::unique_ptr<AtomicOutput>> outputs;
  const auto stage = [&](const std::string& ext) {
    std::filesystem::path p = fll;
    p.replace_extension(ext);
    outputs.push_back(std::make_unique<AtomicOutput>(p));
    return outputs.back().get();
  };
  const bool live = !o.quiet && ::isatty(STDERR_FILENO) == 1;
  const auto note = [&](const std::string& s) {
    if (live) fmt::print(stderr, "swerve fit: {}\n", s);
  };
  std::optional<tbb::global_control> limit;
  if (o.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(o.threads));

  const double cpu0 = process_cpu_s();
  const auto wall0 = std::chrono::steady_clock::now();
  fuzzy::TrainingSet set;
  fuzzy::TrainingOptions to;
  to.heldout_fraction = o.heldout_fraction;
  to.seed = o.seed;
  to.sample_interval_s = o.sample_interval_s;
  if (from_training_set) {
    note("reading the training set " + o.input + " (its stored split is used)");
    set = fuzzy::read_training_set(o.input);
  } else {
    note("extracting training samples from " + o.input);
    set = fuzzy::extract_training_set(o.input, to);
  }
  for (std::size_t k = 0; k < o.also.size(); ++k) {
    note("extracting training samples from " + o.also[k]);
    fuzzy::append_training_set(set, fuzzy::extract_training_set(o.also[k], to), k + 1);
  }
  fuzzy::FitOptions fo;
  fo.structure = fuzzy::parse_fit_structure(o.structure, "--structure");
  const fuzzy::Structure& structure = fuzzy::structure(fo.structure);
  const bool fixed_grid = structure.fixed_grid();
  if (fixed_grid && !o.inputs.empty())
    throw InputError(
        fmt::format("--inputs: the {} structure reads exactly {}", o.structure, fuzzy::grid_input_list(fo.structure)));
  if (!o.cascade_law.empty()) {
    if (!fixed_grid) throw InputError("--cascade-law: needs --structure cascade or labels (its prior)");
    fo.cascade_law = fuzzy::parse_cascade_law(o.cascade_law, "--cascade-law");
  }
  fo.inputs = !o.inputs.empty() ? fuzzy::parse_fit_inputs(o.inputs, "--inputs")
              : fixed_grid      ? fuzzy::grid_fit_inputs(fo.structure)
                                : fuzzy::default_fit_inputs();
  if (o.outputs != "fraction" && o.outputs != "absolute")
    throw InputError(fmt::format("--outputs: '{}' is neither 'fraction' nor 'absolute'", o.outputs));
  fo.fraction_outputs = o.outputs == "fraction";
  if (fixed_grid && !fo.fraction_outputs)
    throw InputError(fmt::format("--outputs: the {} structure outputs fractions", o.structure));
  fo.terms = o.terms;
  fo.label_min_weight = o.label_min_weight;
  fo.seed = o.seed;
  // The cascade's rules are not fitted to the samples, so tuning them towards
  // the samples' steer would only undo the law; the labels' conclusions
  // already are their cells' weighted means: no tuning unless asked for.
  fo.tune_generations = fixed_grid && !o.tune_generations_given ? 0 : o.tune_generations;
  fo.tune_population = o.tune_population;
  note(fmt::format("fitting {} samples of {} cases ({} rules, then {} generations of tuning)", set.count(),
                   set.cases.size(), o.structure, fo.tune_generations));
  std::optional<fuzzy::DaggerResult> dagger;
  std::filesystem::path dagger_dir;
  if (dagger_grid) {
    dagger_dir = o.dagger_dir.empty() ? std::filesystem::path(fll).replace_extension(".dagger")
                                      : std::filesystem::path(o.dagger_dir);
    d.fit = fo;
    d.sweep.threads = o.threads;
    d.sweep.stop_requested = stop_requested;
    std::unique_ptr<ProgressPrinter> progress;
    if (!o.quiet) {
      d.sweep.on_start = [&](std::function<ProgressCounts()> sample) {
        progress = std::make_unique<ProgressPrinter>(stderr, live, std::move(sample));
      };
      d.sweep.on_finish = [&] {
        if (progress) progress->stop();
      };
    }
    note(fmt::format("DAgger: {} iterations on {} scenarios of {}, labels in {}", o.iterations,
                     dagger_grid->cases.size(), o.dagger_grid, dagger_dir.string()));
    const auto told = [&](const fuzzy::DaggerIteration& it) {
      progress.reset();
      if (!o.quiet)
        fmt::print(stderr,
                   "swerve fit: DAgger iteration {}: {} samples, {} rules by labels, training success {}/{}, {} states "
                   "labelled ({} by a successful re-solve){}\n",
                   it.iteration, it.samples, it.rules_from_labels, it.training.successes, it.training.scenarios,
                   it.states, it.label_successes, it.labels_resumed ? " (resumed)" : "");
    };
    StopSignals signals;
    dagger = fuzzy::run_dagger(set, o.input, *dagger_grid, dagger_dir, d, told);
    if (dagger->interrupted) {
      fmt::print(stderr,
                 "swerve: interrupted: the labels committed so far are in {}; run the same command to continue\n",
                 dagger_dir.string());
      std::exit(130);
    }
    fuzzy::write_training_set(dagger_dir / "labels.train.h5", dagger->set);
    set = dagger->best_set;
  }
  fuzzy::FitResult fit = dagger ? *dagger->fit : fuzzy::fit_controller(set, fo);
  const fuzzy::FitReport& r = fit.report;
  std::optional<fuzzy::ClosedLoopTuneResult> cl;
  if (tune_grid) {
    fuzzy::ClosedLoopTuneOptions co;
    co.generations = o.closed_loop_generations;
    co.population = o.closed_loop_population;
    co.seed = o.seed;
    co.consequents = o.closed_loop_rules;
    note(fmt::format("closed-loop tuning on {} scenarios of {} ({} generations of {})", tune_grid->cases.size(),
                     o.closed_loop_grid, co.generations, co.population));
    cl = fuzzy::tune_closed_loop(fit.layout, fit.rules, fit.genes, *tune_grid, co);
    fit.engine = cl->engine;
  }
  const double cpu_s = process_cpu_s() - cpu0;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  std::vector<std::string> written;
  for (const std::string& f : formats) {
    for (const fuzzy::ExportFile& file : fuzzy::export_engine(fit.engine, f, fll.stem().string(), c_real)) {
      AtomicOutput* out = stage(file.extension);
      write_text(out->temp(), file.text);
      written.push_back(out->final_path().string());
    }
  }
  AtomicOutput* train = stage(".train.h5");
  fuzzy::write_training_set(train->temp(), set);
  written.push_back(train->final_path().string());
  for (auto& out : outputs) out->commit();

  std::vector<std::string> input_names;
  for (const auto& in : fit.engine.inputs()) input_names.push_back(in.name);
  if (o.json) {
    nlohmann::ordered_json j;
    j["input"] = o.input;
    j["also"] = o.also;
    j["from_training_set"] = from_training_set;
    j["source_case_count"] = set.source_case_count;
    j["successful_cases"] = set.cases.size();
    j["training_cases"] = r.training_cases;
    j["heldout_cases"] = r.heldout_cases;
    j["training_samples"] = r.training_samples;
    j["heldout_samples"] = r.heldout_samples;
    j["inputs"] = input_names;
    j["terms"] = o.terms;
    j["rule_count"] = r.rule_count;
    j["structure"] = o.structure;
    if (structure.report_json) structure.report_json(r, j);
    j["untuned"] = {{"training", figures_json(r.untuned_training)},
                    {"heldout", figures_json(r.untuned_heldout)},
                    {"fitness", r.untuned_fitness}};
    j["tuned"] = {{"training", figures_json(r.tuned_training)},
                  {"heldout", figures_json(r.tuned_heldout)},
                  {"fitness", r.tuned_fitness},
                  {"generations", r.tune_generations},
                  {"evaluations", r.tune_evaluations}};
    j["time"] = {{"cpu_s", cpu_s},
                 {"wall_s", wall_s},
                 {"rules_cpu_s", r.rules_cpu_s},
                 {"tune_cpu_s", r.tune_cpu_s},
                 {"tune_wall_s", r.tune_wall_s}};
    if (cl)
      j["closed_loop"] = {{"scenarios_file", o.closed_loop_grid},
                          {"cases", o.closed_loop_cases},
                          {"scenarios", cl->start.scenarios},
                          {"start_cost", cl->start.cost},
                          {"start_successes", cl->start.successes},
                          {"tuned_cost", cl->tuned.cost},
                          {"tuned_successes", cl->tuned.successes},
                          {"generations", cl->generations},
                          {"evaluations", cl->evaluations},
                          {"cpu_s", cl->cpu_s},
                          {"wall_s", cl->wall_s}};
    if (dagger) {
      nlohmann::ordered_json its = nlohmann::ordered_json::array();
      for (const fuzzy::DaggerIteration& it : dagger->iterations)
        its.push_back({{"iteration", it.iteration},
                       {"samples", it.samples},
                       {"rules_from_labels", it.rules_from_labels},
                       {"rules_from_prior", it.rules_from_prior},
                       {"training_successes", it.training.successes},
                       {"training_scenarios", it.training.scenarios},
                       {"training_cost", it.training.cost},
                       {"states", it.states},
                       {"labels_added", it.labels},
                       {"label_successes", it.label_successes},
                       {"replay_wall_s", it.replay_wall_s},
                       {"label_wall_s", it.label_wall_s},
                       {"labels_resumed", it.labels_resumed}});
      j["dagger"] = {{"scenarios_file", o.dagger_grid},
                     {"dir", dagger_dir.string()},
                     {"best_iteration", dagger->iterations[dagger->best].iteration},
                     {"iterations", its}};
    }
    j["written"] = written;
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("swerve fit: {}: {} of {} cases successful; {} training cases ({} samples), {} held back ({} samples)\n",
             o.input, set.cases.size(), set.source_case_count, r.training_cases, r.training_samples, r.heldout_cases,
             r.heldout_samples);
  std::vector<std::string> axes_text;  // "5 clear_ratio", in the engine's input order
  for (const auto& in : fit.engine.inputs()) axes_text.push_back(fmt::format("{} {}", in.terms.size(), in.name));
  const std::string terms_text =
      fixed_grid ? fmt::format("{} structure: fixed axes of {} terms", o.structure, fmt::join(axes_text, ", "))
                 : fmt::format("{} terms on each of the inputs {}", o.terms, fmt::join(input_names, ", "));
  fmt::print("rules: {} ({}); coverage: training {:.1f}%, held back {:.1f}%\n", r.rule_count, terms_text,
             100.0 * r.tuned_training.coverage, 100.0 * r.tuned_heldout.coverage);
  if (structure.report_text) fmt::print("{}", structure.report_text(r));
  fmt::print("RMSE                       steer [rad]    brake [N]\n");
  const auto row = [](const char* what, const fuzzy::ErrorFigures& e) {
    fmt::print("  {:<24} {:>11.5f} {:>12.1f}\n", what, e.rmse_steer_rad, e.rmse_brake_n);
  };
  if (r.tune_generations == 0) {  // nothing tuned towards the samples: one surface to report
    row("held back", r.tuned_heldout);
    row("training", r.tuned_training);
  } else {
    row("untuned, held back", r.untuned_heldout);
    row("tuned, held back", r.tuned_heldout);
    row("untuned, training", r.untuned_training);
    row("tuned, training", r.tuned_training);
    fmt::print("tuning: {} generations, {} evaluations, fitness {:.6g} -> {:.6g}\n", r.tune_generations,
               r.tune_evaluations, r.untuned_fitness, r.tuned_fitness);
  }
  if (cl)
    fmt::print(
        "closed-loop tuning on {} scenarios of {}: {} generations, {} evaluations; successes {} -> {}, cost "
        "{:.6g} -> {:.6g}; {:.1f} s CPU\n",
        cl->start.scenarios, o.closed_loop_grid, cl->generations, cl->evaluations, cl->start.successes,
        cl->tuned.successes, cl->start.cost, cl->tuned.cost, cl->cpu_s);
  if (dagger) {
    fmt::print("DAgger on {} ({} scenarios), labels in {}:\n", o.dagger_grid, dagger_grid->cases.size(),
               dagger_dir.string());
    fmt::print(
        "  iteration  samples  rules by labels  training success  states labelled (re-solve succeeded)  "
        "labels wall\n");
    for (const fuzzy::DaggerIteration& it : dagger->iterations)
      fmt::print("  {:>9}  {:>7}  {:>7}/{:<7}  {:>9}/{:<7}  {:>15} ({:>4})  {:>18.0f} s{}\n", it.iteration, it.samples,
                 it.rules_from_labels, it.rules_from_labels + it.rules_from_prior, it.training.successes,
                 it.training.scenarios, it.states, it.label_successes, it.label_wall_s,
                 it.labels_resumed ? " (resumed)" : "");
    fmt::print("kept iteration {} (most training successes)\n", dagger->iterations[dagger->best].iteration);
  }
  if (r.tune_generations == 0)
    fmt::print("fit time: {:.2f} s CPU ({:.2f} s wall)\n", cpu_s, wall_s);
  else
    fmt::print("fit time: {:.2f} s CPU ({:.2f} s wall); rules {:.2f} s CPU, tuning {:.2f} s CPU\n", cpu_s, wall_s,
               r.rules_cpu_s, r.tune_cpu_s);
  fmt::print("wrote {}\n", fmt::join(written, " "));
}

}  // namespace

void add_fit(CLI::App& app) {
  auto o = std::make_shared<FitCliOptions>();
  CLI::App* cmd =
      app.add_subcommand("fit",
                         "Fit a Mamdani fuzzy controller from a dataset's successful cases (the --structure's rules, "
                         "DE tuning if asked); writes "
                         "the rulebase and OUTPUT.train.h5 (the training set; give it as input to repeat the fit)");
  cmd->add_option("data", o->input, "dataset from swerve generate/solve, or a .train.h5 written by an earlier fit")
      ->required();
  cmd->add_option("--also", o->also,
                  "another dataset whose successful cases add training samples (repeatable): e.g. the same grid "
                  "solved with other actuators, so that the rules learn the states those lead to");
  cmd->add_option("-o,--output", o->output, "rulebase to write (.fll; other formats beside it)")->required();
  cmd->add_option("--formats", o->formats, "comma-separated: fll, fis, fcl, c (OUTPUT.c and OUTPUT.h)")
      ->capture_default_str();
  cmd->add_option("--c-real", o->c_real, "arithmetic of the c format: double or float")->capture_default_str();
  cmd->add_option("--inputs", o->inputs,
                  "comma-separated features the rulebase reads (default: brake_ratio,phase,lateral_error_m,"
                  "lateral_speed_mps,speed_mps,friction)");
  cmd->add_option("--outputs", o->outputs,
                  "fraction: steer_fraction, brake_fraction (of the friction-limited steer angle and mu m g at the "
                  "sensed speed); absolute: steer_rad, brake_n")
      ->capture_default_str();
  std::string structure_help;
  for (const fuzzy::Structure& st : fuzzy::structures())
    structure_help += fmt::format("{}{}: {}", structure_help.empty() ? "" : "; ", st.name, st.help);
  cmd->add_option("--structure", o->structure, structure_help)->capture_default_str();
  cmd->add_option("--label-min-weight", o->label_min_weight,
                  "labels structure: a cell whose labels weigh less than this (in samples) takes the nearest "
                  "labelled cell of its brake_ratio term, or the prior if that term has none")
      ->capture_default_str();
  cmd->add_option("--dagger", o->dagger_grid,
                  "DAgger on these scenarios (a grid file): replay, label the visited states by solving again from "
                  "them, refit; keeps the iteration with the most closed-loop successes (resumable)");
  o->model.add_to(*cmd, "the --dagger and --closed-loop-tune scenarios are driven and solved on");
  cmd->add_option("--iterations", o->iterations, "DAgger's rounds of labelling")->capture_default_str();
  cmd->add_option("--dagger-states", o->dagger_states, "visited states labelled per scenario and iteration")
      ->capture_default_str();
  cmd->add_option("--dagger-label-weight", o->dagger_label_weight,
                  "how many trajectory samples one DAgger label counts as in the labels structure's fit")
      ->capture_default_str();
  cmd->add_option("--dagger-label-lookahead-s", o->dagger_lookahead_s,
                  "a DAgger label's outputs (steer, brake) are the re-solved plan's command this far ahead [s]; the "
                  "labels structure learns the plan's next push instead")
      ->capture_default_str();
  cmd->add_option("--dagger-trajectory-weight", o->dagger_trajectory_weight,
                  "what the dataset's trajectory samples weigh beside the DAgger labels (0: start from the prior)")
      ->capture_default_str();
  cmd->add_option("--dagger-friction-bias-max", o->dagger_randomise.friction_bias_max,
                  "domain randomisation: each DAgger replay's friction estimate bias ~ U(-max, max)")
      ->capture_default_str();
  cmd->add_option("--dagger-noise-max", o->dagger_randomise.noise_max,
                  "domain randomisation: each replay's ego and obstacle sensing noise multiple ~ U(0, max)")
      ->capture_default_str();
  cmd->add_option("--dagger-latency-max-s", o->dagger_randomise.latency_max_s,
                  "domain randomisation: each replay's obstacle latency ~ U(0, max) [s]")
      ->capture_default_str();
  cmd->add_option("--dagger-lead-decel-share", o->dagger_randomise.lead_decel_share,
                  "domain randomisation: the share of replays that estimate the lead's deceleration")
      ->capture_default_str();
  cmd->add_option("--dagger-dir", o->dagger_dir,
                  "where DAgger keeps its labels (default: OUTPUT with .dagger for .fll); run the same command "
                  "again to resume");
  cmd->add_option("--cascade-law", o->cascade_law,
                  "the cascade law's clear_gain,clear_limit,track_limit,stop_band,yaw_gain,brake_stop instead of the "
                  "defaults 1.3,1,fitted,2,2,1.5");
  cmd->add_option("--terms", o->terms, "fuzzy sets per variable")->capture_default_str();
  cmd->add_option("--heldout-fraction", o->heldout_fraction, "fraction of successful cases held back (split by case)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the split and the tuning")->capture_default_str();
  CLI::Option* tune_gens = cmd->add_option("--tune-generations", o->tune_generations,
                                           "DE generations tuning the membership functions (0: none)")
                               ->capture_default_str();
  cmd->add_option("--tune-population", o->tune_population, "DE population of the tuning")->capture_default_str();
  cmd->add_option("--sample-interval-s", o->sample_interval_s, "time between training samples of a trajectory [s]")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads of the tuning (0: every core)")->capture_default_str();
  cmd->add_option("--closed-loop-tune", o->closed_loop_grid,
                  "then tune the term centres by DE against closed-loop outcomes on this grid's scenarios "
                  "(training scenarios, never the held-out ones)");
  cmd->add_option("--closed-loop-cases", o->closed_loop_cases, "only these scenarios: START:STOP[:STEP]")
      ->capture_default_str();
  cmd->add_option("--closed-loop-generations", o->closed_loop_generations, "DE generations of the closed-loop tuning")
      ->capture_default_str();
  cmd->add_option("--closed-loop-population", o->closed_loop_population, "DE population of the closed-loop tuning")
      ->capture_default_str();
  cmd->add_flag("--closed-loop-rules", o->closed_loop_rules,
                "the closed-loop tuning also chooses every rule's conclusions (not only the term centres)");
  cmd->add_flag("--json", o->json, "print the report as one JSON object");
  cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr");
  cmd->callback([o, tune_gens] {
    o->tune_generations_given = tune_gens->count() > 0;
    run(*o);
  });
}

}  // namespace swerve::cli
