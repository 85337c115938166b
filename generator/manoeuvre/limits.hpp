#pragma once
// The physical limits of docs/method.md §8: the least gap (ego front bumper to obstacle
// rear at t = 0) with which braking, steering, a full lane change, or braking
// and steering together at the friction limit can still avoid the obstacle.
// Point-mass kinematics with piecewise-constant accelerations, solved exactly;
// no optimiser result may beat combined_gap_m.

namespace swerve {

struct LimitInputs {
  double v0_mps = 0.0;         // ego speed at t = 0
  double v_obj_mps = 0.0;      // obstacle speed along +x, >= 0
  double a_obj_mps2 = 0.0;     // obstacle deceleration to a stop, >= 0 (0 = constant speed)
  double mu = 1.0;             // friction coefficient (the surface's Pacejka D), >= 0
  double gravity_mps2 = 9.81;  // > 0
  double s_m = 0.0;            // required lateral shift (case.hpp's passing_shift); >= 0
  double delay_s = 0.0;        // reaction/actuator delay: ego holds its speed, no steer
};

// Throws InputError naming the field when an input is negative, NaN or infinite
// (gravity must be > 0). Every function below calls it.
void validate(const LimitInputs& in);

// All gaps are >= 0 and in metres. When s_m == 0 the obstacle is not in the
// path and every gap is 0; an obstacle that the ego never reaches needs gap 0;
// a gap is +inf when no such manoeuvre avoids it (only possible with mu == 0).

// Full braking at mu·g after the delay, to a stop: the largest ego travel minus
// obstacle travel over all time. Static obstacle: v0·delay + v0²/(2 mu g).
double braking_only_gap_m(const LimitInputs& in);

// Constant speed, lateral acceleration mu·g after the delay until the shift s
// is made at t_s = delay + sqrt(2 s/(mu g)); the largest relative travel up to t_s.
double steering_only_gap_m(const LimitInputs& in);

// As steering_only_gap_m with t_s = delay + sqrt(4 s/(mu g)): accelerate
// sideways for half the shift, decelerate for the other, end with no lateral speed.
double lane_change_gap_m(const LimitInputs& in);

// Braking and steering with the force at the friction limit in one direction
// theta from the longitudinal axis, for a given theta (0 = pure braking,
// pi/2 = pure steering). Static obstacle, still moving at t_s:
// v0·delay + v0 sqrt(2 s/(mu g sin theta)) − s cot theta.
double combined_gap_at_m(const LimitInputs& in, double theta_rad);

struct CombinedOptimum {
  double gap_m = 0.0;
  double theta_rad = 0.0;
};
// The minimum of combined_gap_at_m over theta in [0, pi/2]: a 257-point grid,
// then golden-section refinement around the best grid point (the function has
// a kink where the ego stops just at t_s, so no derivatives are used).
CombinedOptimum combined_optimum(const LimitInputs& in);
double combined_gap_m(const LimitInputs& in);

// The lowest ego speed above which steering needs a shorter gap than braking,
// with every other input as given (in.v0_mps is ignored). Static obstacle:
// 2 sqrt(2 s mu g); constant-speed obstacle: v_obj + 2 sqrt(2 s mu g); a
// braking obstacle is solved numerically. +inf if steering never wins below
// 300 m/s (or mu == 0), 0 if s == 0.
double steer_beats_brake_speed_mps(const LimitInputs& in);

struct Limits {
  double braking_gap_m = 0.0;
  double steering_gap_m = 0.0;
  double lane_change_gap_m = 0.0;
  double combined_gap_m = 0.0;
  double combined_theta_rad = 0.0;  // force direction at the combined optimum
  double steer_beats_brake_speed_mps = 0.0;
};
Limits limits_for(const LimitInputs& in);

// > 1: the case is wider than the least gap any manoeuvre needs; < 1: no
// manoeuvre can avoid the obstacle. +inf when the combined limit is 0.
double gap_over_combined_limit(double gap_m, const Limits& limits);

// Which limits a case's gap lies beyond, for the dataset (docs/method.md §8).
struct LimitsBeaten {
  bool braking = false;      // gap > braking limit: braking alone avoids
  bool steering = false;     // gap > steering limit: swerving alone avoids
  bool lane_change = false;  // gap > lane-change limit
  bool combined = false;     // gap > combined limit: some manoeuvre may avoid
};
LimitsBeaten limits_beaten(double gap_m, const Limits& limits);

}  // namespace swerve
