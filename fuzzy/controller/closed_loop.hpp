#pragma once
// The fuzzy controller as a closed-loop driver for `swerve replay`: at each
// control instant the features of fuzzy/controller/features.hpp are computed from the
// sensed state and the sensed obstacle, the engine is evaluated, and its
// outputs are mapped back to steer and brake for the side chosen at t = 0
// (evasion_side: the rulebase is fitted on left evasions only).
//
// The rulebase's inputs are matched to the features BY NAME: every input
// must be one of feature_names (any order; a rulebase may use a subset), and
// the outputs must be exactly steer_rad and brake_n, or steer_fraction and
// brake_fraction (fractions of output_scales at the sensed speed and surface). Anything else is an
// InputError naming the file and the variable.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fuzzy/controller/features.hpp"
#include "fuzzy/controller/friction_estimate.hpp"
#include "fuzzy/engine/engine.hpp"
#include "generator/replay/controller.hpp"
#include "generator/replay/dead_time.hpp"

namespace swerve::fuzzy {

// How a rulebase's variables map onto the features and outputs.
struct FeatureBinding {
  std::vector<std::size_t> input_feature;  // per engine input: index into feature_names
  std::size_t steer_output = 0, brake_output = 1;
  bool fractions = false;  // outputs steer_fraction/brake_fraction (times output_scales) instead of rad/N
};

// Throws InputError "FILE: ..." when the engine's variables do not fit.
FeatureBinding bind_features(const Engine& engine, const std::string& file);

class FuzzyController final : public Controller {
 public:
  // `engine` must outlive the controller (one engine, one workspace per controller).
  FuzzyController(const Engine& engine, FeatureBinding binding);
  void start(const Scenario& sc, const VehicleConfig& cfg) override;
  Input command(double t_s, const State& sensed, const SensedMotion& motion, const SensedObstacle& obstacle,
                double* log) override;
  // The full feature vector, then the side sign (+1 left, -1 right).
  std::vector<std::string> log_names() const override;

 private:
  const Engine& engine_;
  FeatureBinding binding_;
  Workspace ws_;
  std::vector<double> in_, out_;
  Scenario sc_;
  VehicleParams vehicle_;
  TyreParams tyre_;  // the believed tyre, its friction the running estimate's
  FrictionEstimate estimate_;
  double slip_90_rad_ = 0.0;
  static constexpr double kFullPressureFriction = 2.0;  // of the believed friction; see start()
  double brake_full_n_ = 0.0;                           // the command for full braking
  Side side_ = Side::left;
  std::optional<DeadTimePredictor> predictor_;  // the believed car's, when it has a dead time or a brake build-up
  Input held_{};                                // the last command given
};

// One FuzzyController per call, all sharing `engine` (which must outlive them).
ControllerFactory fuzzy_controller_factory(const Engine& engine, FeatureBinding binding);

}  // namespace swerve::fuzzy
