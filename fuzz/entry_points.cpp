#include "fuzz/entry_points.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "fuzzy/controller/closed_loop.hpp"
#include "fuzzy/engine/engine.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/learn/training_set.hpp"
#include "generator/io/dataset.hpp"
#include "generator/io/input_csv.hpp"
#include "generator/io/vehicle_toml.hpp"
#include "generator/manoeuvre/case.hpp"
#include "generator/manoeuvre/encoding.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/sim/simulate.hpp"
#include "generator/sweep/digest.hpp"
#include "generator/sweep/grid.hpp"
#include "generator/sweep/inspect.hpp"
#include "generator/sweep/merge.hpp"
#include "generator/sweep/parts.hpp"
#include "generator/sweep/selection.hpp"
#include "generator/sweep/shard.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzz {

namespace {

// What must hold of an accepted input; a violation is a finding, not bad input.
void require(bool ok, std::string_view what) {
  if (!ok) throw std::logic_error(fmt::format("fuzz invariant violated: {}", what));
}

template <class F>
Verdict verdict_of(F&& f) {
  try {
    f();
    return {true, {}};
  } catch (const InputError& e) {
    return {false, e.what()};
  }
}

void require_finite(const Trajectory& tr, std::string_view what) {
  for (const Sample& s : tr.samples)
    for (const SampleColumn& c : sample_columns)
      if (!c.obstacle_only || tr.has_obstacle)
        require(std::isfinite(s.*c.member), fmt::format("{}: {} is {} at t = {} s", what, c.name, s.*c.member, s.t_s));
}

// The cases generate and replay would run, checked as they would be prepared.
void prepare_cases(const Grid& grid) {
  const std::vector<std::size_t> all =
      selected_cases(parse_case_selection("all", "--cases"), grid.cases.size(), "--cases");
  require(all.size() == grid.cases.size(), "the selection 'all' holds every case");
  if (all.size() >= 2) {
    const auto shards = partition_cases(grid, all, 2);
    require(shards[0].size() + shards[1].size() == all.size(), "two shards hold every case once");
    shard_balance(grid, shards);
  }
  DatasetHeader header;
  header.grid_toml = grid.text;
  header.grid_name = grid.name;
  header.grid_case_count = grid.cases.size();
  dataset_root(grid.settings, header);
  // Every case's own preparation is cheap but a grid may hold a million: the
  // first ones and the last stand for the rest (they share the code path).
  const std::size_t n = grid.cases.size();
  for (std::size_t k = 0; k < n; k = k < 31 ? k + 1 : (k == n - 1 ? n : n - 1)) {
    const CaseSpec& c = grid.cases[k];
    const ResolvedCase rc = resolve_case(c, grid.settings);
    const double horizon_s = rc.horizon_s;
    require(std::isfinite(horizon_s) && horizon_s > 0.0 && horizon_s <= 200.0,
            fmt::format("case {}: horizon {} s", k, horizon_s));
    const EncodingSettings& enc = rc.encoding;
    validate(enc);
    std::vector<double> genes(gene_count(enc), 0.5);
    repair(genes, enc);
    const Manoeuvre m = decode(genes, enc);
    for (double t = 0.0; t <= horizon_s; t += horizon_s / 16.0)
      require(std::isfinite(m.steer_rad(t)) && std::isfinite(m.brake_n(t)),
              fmt::format("case {}: decoded commands", k));
    case_cost(c, grid.settings);
  }
}

}  // namespace

Verdict grid_input(std::string_view text) {
  return verdict_of([&] { prepare_cases(parse_grid(text, "fuzz.toml")); });
}

Verdict vehicle_input(std::string_view text) {
  return verdict_of([&] {
    VehicleConfig cfg;
    apply_vehicle_text(text, "fuzz-vehicle.toml", cfg);
    // What simulate and solve do with a vehicle: run it. 2 s of a braked swerve
    // at 90 km/h towards an obstacle, coarse step (the physics, not the accuracy).
    Scenario sc;
    sc.speed_mps = 25.0;
    sc.obstacle = Obstacle{40.0, 4.5, 1.8, 0.0, 0.0, 0.0};
    SimSettings st;
    st.step_s = 0.01;
    st.duration_s = 2.0;
    st.output_interval_s = 0.1;
    const auto command = [](double t) { return Input{0.1 * std::sin(3.0 * t), t > 0.5 ? 8000.0 : 0.0}; };
    for (Model model : {Model::single_track, Model::double_track, Model::point})
      require_finite(simulate(model, cfg, sc, st, command), "vehicle file trajectory");
    CaseSpec c;
    c.speed_mps = 25.0;
    c.obstacle = *sc.obstacle;
    for (Surface s : {Surface::dry, Surface::wet, Surface::snow, Surface::ice}) {
      c.surface = s;
      const double h = estimate_horizon_s(c, cfg);
      require(std::isfinite(h) && h > 0.0, "vehicle file horizon");
      case_limits(c, cfg, 0.2);
    }
  });
}

Verdict simulate_csv_input(std::string_view text) {
  return verdict_of([&] {
    const InputTable table = parse_input_csv(text, "fuzz-inputs.csv");
    const double duration_s = simulate_duration_s(table, std::nullopt);
    SimSettings st;
    st.step_s = 0.01;
    st.duration_s = std::min(duration_s, 10.0);
    st.output_interval_s = 0.1;
    Scenario sc;
    sc.speed_mps = 80.0 / 3.6;
    require_finite(simulate(Model::single_track, VehicleConfig{}, sc, st, [&](double t) { return table.at(t); }),
                   "simulate trajectory");
  });
}

Verdict fll_input(std::string_view text) {
  return verdict_of([&] {
    const fuzzy::Engine engine = fuzzy::read_fll(text, "fuzz.fll");
    // replay binds the inputs to features; a rulebase it refuses is still one eval runs.
    try {
      fuzzy::bind_features(engine, "fuzz.fll");
    } catch (const InputError&) {
    }
    fuzzy::Workspace ws = engine.make_workspace();
    std::vector<double> in(engine.inputs().size()), out(engine.outputs().size());
    for (int probe = 0; probe < 6; ++probe) {
      for (std::size_t i = 0; i < in.size(); ++i) {
        const fuzzy::InputVariable& v = engine.inputs()[i];
        const double span = v.maximum - v.minimum;
        const std::array<double, 6> at{v.minimum,
                                       v.maximum,
                                       v.minimum + 0.5 * span,
                                       v.minimum + 0.37 * span,
                                       v.minimum - 0.5 * span - 1.0,
                                       v.maximum + 0.5 * span + 1.0};
        in[i] = at[static_cast<std::size_t>(probe + static_cast<int>(i)) % at.size()];
      }
      engine.process(in.data(), out.data(), ws);
    }
    // read_fll(to_fll(e)) == e: what fit writes must read back.
    const std::string once = fuzzy::to_fll(engine);
    const std::string twice = fuzzy::to_fll(fuzzy::read_fll(once, "fuzz-roundtrip.fll"));
    require(once == twice, "FLL round trip changes the engine");
  });
}

Verdict h5_input(std::span<const std::uint8_t> bytes, const std::filesystem::path& scratch_dir) {
  const std::filesystem::path input = scratch_dir / "input.h5";
  {
    std::ofstream f(input, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    f.close();
    if (!f) throw std::runtime_error("fuzz: cannot write " + input.string());
  }
  Verdict v{false, {}};
  const auto attempt = [&](auto&& read) {
    const Verdict r = verdict_of(read);
    if (r.accepted)
      v = r;
    else if (v.error.empty())
      v.error = r.error;
  };
  attempt([&] { inspect_dataset(input); });  // inspect: overview, schema check and digest
  attempt([&] {                              // fit: a training set, or a dataset to extract one from
    if (fuzzy::is_training_set_file(input))
      fuzzy::read_training_set(input);
    else
      fuzzy::extract_training_set(input, fuzzy::TrainingOptions{});
  });
  attempt([&] {  // merge: one input holding its whole selection
    const std::filesystem::path merged = scratch_dir / "merged.h5";
    MergeOptions mo;
    mo.complete = true;
    mo.created_utc = "2000-01-01T00:00:00Z";
    merge_datasets({input}, merged, mo);
    content_digest(merged);
    std::filesystem::remove(merged);
  });
  attempt([&] { read_part(input); });  // generate --resume: a committed part
  std::filesystem::remove(input);
  return v;
}

}  // namespace swerve::fuzz
