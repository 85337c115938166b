#include "fuzzy/controller/closed_loop.hpp"

#include <fmt/format.h>

#include <cmath>

#include "generator/util/error.hpp"
#include "generator/vehicle/tyre.hpp"

namespace swerve::fuzzy {

namespace {

std::string known_features() {
  std::string s;
  for (std::string_view n : feature_names) s += fmt::format("{}{}", s.empty() ? "" : ", ", n);
  return s;
}

}  // namespace

FeatureBinding bind_features(const Engine& engine, const std::string& file) {
  FeatureBinding b;
  for (const InputVariable& in : engine.inputs()) {
    const std::size_t k = feature_index(in.name);
    if (k == feature_count)
      throw InputError(fmt::format("{}: input variable '{}' is not a feature replay can sense (the features are: {})",
                                   file, in.name, known_features()));
    for (std::size_t j : b.input_feature)
      if (j == k) throw InputError(fmt::format("{}: input variable '{}' appears twice", file, in.name));
    b.input_feature.push_back(k);
  }
  const auto& outs = engine.outputs();
  const auto index = [&](std::string_view name) {
    for (std::size_t i = 0; i < outs.size(); ++i)
      if (outs[i].name == name) return i;
    return outs.size();
  };
  b.fractions = index(fraction_output_names[0]) < outs.size() || index(fraction_output_names[1]) < outs.size();
  const auto& names = b.fractions ? fraction_output_names : output_names;
  const auto find = [&](std::string_view name) {
    const std::size_t i = index(name);
    if (i == outs.size())
      throw InputError(
          fmt::format("{}: no output variable '{}' (a controller rulebase has outputs {} and {}, or {} and {})", file,
                      name, output_names[0], output_names[1], fraction_output_names[0], fraction_output_names[1]));
    return i;
  };
  b.steer_output = find(names[0]);
  b.brake_output = find(names[1]);
  if (outs.size() != output_count)
    throw InputError(fmt::format("{}: {} output variables; a controller rulebase has exactly {} and {} (or {} and {})",
                                 file, outs.size(), names[0], names[1], fraction_output_names[0],
                                 fraction_output_names[1]));
  return b;
}

FuzzyController::FuzzyController(const Engine& engine, FeatureBinding binding)
    : engine_(engine),
      binding_(std::move(binding)),
      ws_(engine.make_workspace()),
      in_(engine.inputs().size()),
      out_(engine.outputs().size()) {}

void FuzzyController::start(const Scenario& sc, const VehicleConfig& cfg) {
  sc_ = sc;
  vehicle_ = cfg.vehicle;
  tyre_ = cfg.surfaces.tyre(sc.surface, cfg.switches);
  slip_90_rad_ = slip_at_force_fraction_rad(tyre_, 0.9);
  // Full braking is full pressure: with an ideal-ABS brake (no configured
  // cap) the cap at twice the believed friction, so that the car's ABS, which
  // clamps at the true friction's cap, and not the estimate sets the force:
  // an estimate down to half the true friction still brakes fully. A
  // configured cap is the cap.
  brake_full_n_ = resolved_brake_max_n(cfg.actuators, cfg.vehicle, cfg.switches, kFullPressureFriction * tyre_.D);
  estimate_ = FrictionEstimate(vehicle_, tyre_);
  side_ = evasion_side(sc, cfg.vehicle);
  ws_.restart();
  predictor_.reset();
  if (cfg.actuators.delay_s > 0.0 || cfg.actuators.brake_time_constant_s > 0.0) predictor_.emplace(sc, cfg);
  held_ = {};
}

Input FuzzyController::command(double t_s, const State& sensed_now, const SensedMotion& motion,
                               const SensedObstacle& obstacle_now, double* log) {
  // With a dead time, the features of the state the command will meet (dead_time.hpp).
  const State sensed = predictor_ ? predictor_->predict(t_s, sensed_now, held_) : sensed_now;
  const SensedObstacle obstacle = predictor_ ? obstacle_ahead(obstacle_now, predictor_->horizon_s()) : obstacle_now;
  estimate_.update(sensed_now, motion, predictor_ ? predictor_->brake_now_n() : held_.brake_n);
  tyre_.D = estimate_.mu();
  // The brake decision knows the car's brake build-up as the predictor knows
  // its dead time (features.hpp, brake_ratio).
  const BrakeBuildUp build_up =
      predictor_ ? BrakeBuildUp{predictor_->brake_build_up_left_s(), predictor_->brake_time_constant_s()}
                 : BrakeBuildUp{};
  Features f = features(sensed, obstacle, sc_.road, vehicle_, tyre_, side_, build_up);
  // Whether braking suffices stays judged by the friction believed at the
  // start: a car that began to swerve on that belief and then learnt that
  // the road grips better would otherwise find itself, mid-swerve, in cells
  // that brake straight, which no label reaches with a heading, and end askew
  // (docs/studies/2026-12-25-friction-estimate.md). brake_ratio is the needed
  // deceleration over mu g, capped, and the estimate is never below the
  // belief, so it rescales exactly (and is the same bits while they agree).
  constexpr std::size_t brake_ratio = feature_index("brake_ratio");
  f[brake_ratio] = std::min(brake_ratio_cap, f[brake_ratio] * (tyre_.D / estimate_.prior()));
  for (std::size_t i = 0; i < in_.size(); ++i) in_[i] = f[binding_.input_feature[i]];
  engine_.process(in_.data(), out_.data(), ws_);
  if (log) {
    for (std::size_t k = 0; k < feature_count; ++k) log[k] = f[k];
    log[feature_count] = side_sign(side_);
  }
  // An output no rule fired for, with no finite default, is NaN: no demand
  // then (no steer, no brake) rather than a NaN that would poison the model.
  const OutputScales k =
      binding_.fractions ? output_scales(sensed.vx_mps, tyre_.D, slip_90_rad_, vehicle_) : OutputScales{};
  const double steer = k.steer_rad * out_[binding_.steer_output];
  // A brake fraction of 1 or more asks at least the force that decelerates
  // the car at mu g, which no brake exceeds: that is full braking, the
  // actuator's maximum, with each axle held at its limit (ideal ABS), as
  // brake-only brakes. The force mu m g alone brakes less than that where the
  // brake split does not match the axle loads, and with a brake that builds
  // up over 150 ms it reaches the limit later than brake-only does
  // (docs/studies/2026-12-24-dead-time.md).
  const double fraction = out_[binding_.brake_output];
  const double brake =
      binding_.fractions && fraction >= 1.0 ? std::max(brake_full_n_, k.brake_n * fraction) : k.brake_n * fraction;
  held_ = to_input(std::isfinite(steer) ? steer : 0.0, std::isfinite(brake) ? brake : 0.0, side_);
  return held_;
}

std::vector<std::string> FuzzyController::log_names() const {
  std::vector<std::string> n(feature_names.begin(), feature_names.end());
  n.emplace_back("side");
  return n;
}

ControllerFactory fuzzy_controller_factory(const Engine& engine, FeatureBinding binding) {
  return [&engine, binding] { return std::make_unique<FuzzyController>(engine, binding); };
}

}  // namespace swerve::fuzzy
