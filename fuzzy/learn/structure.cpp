#include "fuzzy/learn/structure.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>

#include "fuzzy/controller/cascade_law.hpp"
#include "fuzzy/controller/label_surface.hpp"
#include "generator/util/error.hpp"

namespace swerve::fuzzy {
namespace {

// The cascade law the fixed-grid structures use (cascade: at every cell;
// labels: as the prior): given, or the defaults with track_limit fitted from
// the optimiser's peak turn in the training set.
CascadeLaw law_for(const TrainingSet& set, const FitOptions& o, FitReport& rep) {
  rep.cascade_law_given = o.cascade_law.has_value();
  rep.cascade_law = o.cascade_law.value_or(CascadeLaw{});
  if (!o.cascade_law) {
    const std::optional<double> limit = fit_track_limit(set, VehicleParams{}.gravity_mps2);
    rep.track_limit_fitted = limit.has_value();
    if (limit) rep.cascade_law.track_limit = *limit;
  }
  return rep.cascade_law;
}

FixedGrid cascade_grid(const TrainingSet& set, const FitSamples&, const FitOptions& o, FitReport& rep) {
  FixedGrid g{cascade_input_axes(), cascade_output_axes(), {}, {}};
  cascade_cell_samples(law_for(set, o, rep), g.inputs, g.cell_x, g.cell_y);
  return g;
}

FixedGrid label_grid(const TrainingSet& set, const FitSamples& s, const FitOptions& o, FitReport& rep) {
  FixedGrid g{label_input_axes(), cascade_output_axes(), {}, {}};
  const LabelCells cells =
      label_cells(g.inputs, s.x, s.demand, s.push_brake, s.w, law_for(set, o, rep), o.label_min_weight);
  rep.rules_from_labels = cells.from_labels + cells.from_nearest;
  rep.rules_from_nearest = cells.from_nearest;
  rep.rules_from_prior = cells.from_prior;
  g.cell_x = cells.centres;
  g.cell_y = cells.values;
  return g;
}

std::string law_text(const FitReport& r, std::string_view what) {
  const CascadeLaw& l = r.cascade_law;
  return fmt::format(
      "{} ({}): lateral demand a = max(min({:.3g} clear_ratio, {:.3g}), stopping_error_m / {:.3g} within +-{:.3g}); "
      "steer fraction = a + {:.3g} (a - turn_ratio); brake fraction {:.3g} while braking suffices, else 0\n",
      what,
      r.cascade_law_given    ? "given"
      : r.track_limit_fitted ? "track_limit fitted"
                             : "the defaults: no training case needs a swerve to fit track_limit on",
      l.clear_gain, l.clear_limit, l.stop_band_m, l.track_limit, l.yaw_gain, l.brake_stop);
}

void law_json(const FitReport& r, nlohmann::ordered_json& j) {
  const CascadeLaw& l = r.cascade_law;
  j["cascade_law"] = {{"given", r.cascade_law_given}, {"track_limit_fitted", r.track_limit_fitted},
                      {"clear_gain", l.clear_gain},   {"clear_limit", l.clear_limit},
                      {"track_limit", l.track_limit}, {"stop_band_m", l.stop_band_m},
                      {"yaw_gain", l.yaw_gain},       {"brake_stop", l.brake_stop}};
}

std::string labels_text(const FitReport& r) {
  const std::size_t all = r.rules_from_labels + r.rules_from_prior;
  return fmt::format(
             "rules set by the optimiser's labels: {} of {} ({:.1f}%; {} of them by the nearest labelled cell's); by "
             "the cascade law (the prior, where no label reaches): {}\n",
             r.rules_from_labels, all,
             100.0 * static_cast<double>(r.rules_from_labels) / static_cast<double>(std::max<std::size_t>(1, all)),
             r.rules_from_nearest, r.rules_from_prior) +
         law_text(r, "prior, cascade law");
}

void labels_json(const FitReport& r, nlohmann::ordered_json& j) {
  j["rules_set_by"] = {
      {"labels", r.rules_from_labels}, {"labels_of_nearest_cell", r.rules_from_nearest}, {"prior", r.rules_from_prior}};
  law_json(r, j);
}

std::string cascade_text(const FitReport& r) { return law_text(r, "cascade law"); }

const std::array<Structure, 3> registry{{
    {FitStructure::labels, "labels",
     "each cell's lateral-acceleration demand and brake from the optimiser's labels there (or in the nearest labelled "
     "cell), the demand steered for through the cascade's yaw loop where braking does not suffice (inputs "
     "brake_ratio,clear_ratio,stopping_error_m,"
     "heading_rad,friction,turn_ratio; the friction terms apart only for the brake past the obstacle; the cascade "
     "law only where a brake_ratio term has no label)",
     "Mamdani controller fitted by swerve fit (each cell's lateral demand and brake what the optimiser's plans achieve "
     "over their next push there, or in the nearest labelled cell; the demand steered for by a yaw loop where braking "
     "does not suffice); inputs "
     "side-normalised to a left evasion",
     label_inputs, label_grid, labels_text, labels_json},
    {FitStructure::wang_mendel,
     "wang-mendel",
     "one rule per visited cell of the samples (the data-driven baseline)",
     "Mamdani controller fitted by swerve fit (Wang-Mendel, tuned by DE); inputs side-normalised to a left evasion",
     {},
     nullptr,
     nullptr,
     nullptr},
    {FitStructure::cascade, "cascade",
     "every cell says a hand-written clearance/stopping law with a yaw-rate inner loop (inputs brake_ratio,"
     "clear_ratio,stopping_error_m,turn_ratio; no RMSE tuning unless --tune-generations is given)",
     "Mamdani controller made by swerve fit (a cascade law: clearance and stopping, then yaw; tuned by DE); inputs "
     "side-normalised to a left evasion",
     cascade_inputs, cascade_grid, cascade_text, law_json},
}};

}  // namespace

std::span<const Structure> structures() { return registry; }

const Structure& structure(FitStructure s) {
  for (const Structure& st : registry)
    if (st.id == s) return st;
  throw InputError("unknown fit structure");
}

std::string_view to_string(FitStructure s) { return structure(s).name; }

std::string fit_structure_names() {
  std::string out;
  for (const Structure& st : registry) out += (out.empty() ? "" : ", ") + std::string(st.name);
  return out;
}

FitStructure parse_fit_structure(std::string_view name, std::string_view where) {
  for (const Structure& st : registry)
    if (st.name == name) return st.id;
  throw InputError(fmt::format("{}: unknown structure '{}' (expected one of {})", where, name, fit_structure_names()));
}

std::string grid_input_list(FitStructure s) { return fmt::format("{}", fmt::join(structure(s).inputs, ",")); }

std::vector<std::size_t> grid_fit_inputs(FitStructure s) { return parse_fit_inputs(grid_input_list(s), "grid inputs"); }

}  // namespace swerve::fuzzy
