#pragma once
// The controller's friction estimate during a manoeuvre: the belief it starts
// from (sensing.hpp's mu_hat, which may be biased), raised by what the tyres
// are seen to hold once the car steers.
//
// At each control instant the sensed slip angles of the two axles (from the
// sensed body velocities, yaw rate and road-wheel steer angle) and the
// believed tyre shape give the side force that each unit of friction would
// make, S = Fz_f shape(alpha_f) + Fz_r shape(alpha_r) (static axle loads;
// shape is the Magic Formula with D = 1). The accelerometer's lateral reading
// gives the side force the tyres make, m a_y. Over the instants with enough
// slip (|S| >= min_excitation m g), a brake at the wheels below
// max_brake_share of m g (braking takes side force through the friction
// ellipse) and the dynamic model's speeds, mu is the least-squares slope of m a_y
// on S, sum(m a_y S) / sum(S^2): the sensors' white noise averages out rather
// than lifting a running maximum. The estimate is max(prior, discount x that
// slope): never below the belief the car started with, so a belief that was
// right or high stays as it was, and a 3% discount leaves the true friction's
// estimate at the prior's when the prior is right.
//
// This is the slip-based estimation of production friction estimators: the
// force-slip slope and the force near saturation both scale with the road's
// friction. It reads the believed tyre shape, so a nominal shape that is not
// the car's biases it (docs/studies/2026-12-25-friction-estimate.md).
#include "generator/replay/controller.hpp"
#include "generator/vehicle/params.hpp"
#include "generator/vehicle/state.hpp"

namespace swerve::fuzzy {

class FrictionEstimate {
 public:
  static constexpr double discount = 0.97;
  static constexpr double min_excitation = 0.2;    // |S| over m g
  static constexpr double max_brake_share = 0.05;  // a brake at the wheels above this share of m g skips the instant
  static constexpr double min_speed_mps = 2.0;     // below it the model blends towards kinematic steering
  static constexpr int min_samples = 3;

  FrictionEstimate() = default;
  FrictionEstimate(const VehicleParams& vehicle, const TyreParams& believed);
  // One control instant: the sensed state and motion, and the brake at the
  // wheels (the command itself for ideal actuators).
  void update(const State& sensed, const SensedMotion& motion, double brake_n);
  double prior() const { return prior_; }
  double mu() const { return mu_; }

 private:
  VehicleParams vehicle_;
  TyreParams shape_;                           // the believed tyre with D = 1
  double fz_front_n_ = 0.0, fz_rear_n_ = 0.0;  // static axle loads
  double prior_ = 0.0, mu_ = 0.0;
  double sum_fs_ = 0.0, sum_ss_ = 0.0;
  int samples_ = 0;
};

}  // namespace swerve::fuzzy
