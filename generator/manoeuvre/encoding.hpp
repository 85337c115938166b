#pragma once
// The manoeuvre encoding (docs/method.md §4, thesis §3.3): a member is a gene vector in
// [0, 1]^n,  [st1, st2 | sp1 … spN | bt1, bt2, bt3 | bp1],  N = steer_points,
// and [… | s0, b0] for a case that starts mid-manoeuvre (start_genes below).
// Times are fractions of the horizon T.
//
// Steer: N knots INSIDE [st1·T, st2·T], value (2 sp_k − 1)·steer_max, plus
// (st1·T, 0) and (st2·T, 0) with zero slope there; zero outside. The knots sit
// at t_k = T (st1 + u_k (st2 − st1)), u_k = k/(N + 1) (docs/method.md §4, the thesis).
// The curve through them is either a clamped cubic spline (C¹ everywhere, C²
// inside) or the thesis's single polynomial of degree N + 3. Both may overshoot
// steer_max between knots (the spline slightly, the polynomial at large N
// badly: Runge); the actuator model clamps, not this code.
//
// Balance (SteerBalance), applied to the knot values after they are read
// from the genes: the steer of a car back in its lane, straight, satisfies two
// linear conditions. For a linear single-track car at constant speed the
// heading change is the yaw-rate gain times ∫δ dt, and once ∫δ dt = 0 the
// sideways shift is the gain times −∫ t δ dt (moments of an LTI response), so
//   lane: the knots are projected (least change) onto ∫δ dt = 0 and ∫ t δ dt = 0
//         (both conditions rather than the heading's alone: they settle far
//         more band cases, docs/studies/2026-12-22-optimiser-figures.md, "Optimiser figures");
//   none: the thesis's encoding, the knots as the genes say;
// then scaled down together if a knot exceeds steer_max (scaling keeps both
// moments zero). Tyres near saturation and braking break the linear argument,
// so the search still refines; what it no longer has to find is the thin set
// of windows that end straight and back in lane, where unbalanced searches
// stall ("swerve and stay", "return and drift"). Needs N > 2; below that the
// steer is left as it is.
//
// Brake: 0 (or the initial brake) before bt1·T, linear ramp to bp1·brake_max at bt2·T, hold until
// bt3·T, then a linear release over brake_release_s (0 = instant) so the force
// stays continuous. The release may run past the horizon; nothing is
// simulated there. If bt1 == bt2 the ramp is a step.
#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace swerve {

enum class SteerShape { clamped_spline, thesis_polynomial };
enum class SteerBalance { none, lane };

// The encoding's defaults, which SolveSettings takes: 6 knots (balanced, 4
// free) solve more band cases than 5 or 7, and the lane balance more than
// none (docs/studies/2026-12-22-optimiser-figures.md, "Optimiser figures").
inline constexpr int default_steer_points = 6;
inline constexpr SteerBalance default_steer_balance = SteerBalance::lane;
inline constexpr double default_brake_release_s = 0.2;

struct EncodingSettings {
  int steer_points = default_steer_points;  // N, >= 0 (thesis "steer order"); polynomial: <= 20
  SteerShape steer_shape = SteerShape::clamped_spline;
  double horizon_s = 0.0;         // T, > 0
  double collision_time_s = 0.0;  // P·T, predicted collision time; +inf = never
  SteerBalance steer_balance = default_steer_balance;
  double steer_max_rad = 0.0;                        // > 0, road-wheel angle for sp = 0 or 1
  double brake_max_n = 0.0;                          // >= 0, force for bp1 = 1
  double brake_release_s = default_brake_release_s;  // >= 0, duration of the linear release after bt3
  // A case that starts mid-manoeuvre has two more genes, s0 and b0 (the
  // last two): what to command from t = 0, the steer (2 s0 − 1)·steer_max
  // held until st1·T and the brake b0·brake_max held until bt1·T. The steer
  // in the window is then the knots' curve plus s0's steer times the cubic
  // h(u) = 1 − 3u² + 2u³ (1 at the window's start, 0 at its end, flat at
  // both), so it goes on from the held value without a jump, and the balance
  // counts that blend in; the brake ramps from b0's. They are free genes,
  // not the wheels' present values, so the search decides what to command
  // now (the first control period of a re-solve is a controller's label).
  bool start_genes = false;
  // What the wheels hold at t = 0: s0 and b0 of the seeds and baselines.
  double initial_steer_rad = 0.0;
  double initial_brake_n = 0.0;
};

// Throws InputError naming the setting when a value is out of range.
void validate(const EncodingSettings& settings);

// Positions of the genes in a member.
struct GeneLayout {
  std::size_t st1 = 0, st2 = 1;
  std::size_t sp_begin = 2, sp_count = 0;
  std::size_t bt1 = 0, bt2 = 0, bt3 = 0, bp1 = 0;
  std::size_t s0 = 0, b0 = 0;  // only with start_genes (else equal to count)
  std::size_t count = 0;
};

GeneLayout gene_layout(const EncodingSettings& settings);
std::size_t gene_count(const EncodingSettings& settings);  // steer_points + 6 (+ 2 with start_genes)

// With start_genes, sets s0 and b0 to the wheels' present steer and brake
// (initial_steer_rad, initial_brake_n, within the genes' range): carry on
// commanding what the car has. Otherwise does nothing.
void hold_start_genes(std::span<double> genes, const EncodingSettings& settings);

// Smallest distance (fraction of T) kept between st1 and P, P and st2, and
// st1 and st2, to make the thesis's strict inequalities hold.
inline constexpr double kSteerTimeMargin = 1e-6;

// Puts any vector (of gene_count length) into [0, 1] and order, in place:
//   - NaN → 0, everything else clipped into [0, 1];
//   - st1, st2 swapped if st1 > st2; bt1 ≤ bt2 ≤ bt3 by sorting;
//   - st1 < P < st2 with P = collision_time_s / horizon_s, when P lies inside
//     (0, 1) with room for the margin (otherwise no collision is predicted in
//     the horizon and only st1 < st2 is kept): a time on the wrong side of P
//     is REFLECTED through P (st2 ← 2P − st2, st1 ← 2P − st1), then clipped,
//     and kept at least kSteerTimeMargin from P. Reflection, unlike clamping
//     to P, keeps the spread of the population's times, so the search does not
//     pile up on the boundary.
// Idempotent: a repaired vector is left bit-for-bit unchanged.
void repair(std::span<double> genes, const EncodingSettings& settings);

class Manoeuvre {
 public:
  Manoeuvre() = default;  // no steer, no brake

  // O(1) in t (the segment index is computed from the knots' rule, not
  // searched), no allocation. The polynomial shape costs O(N) per call.
  double steer_rad(double t_s) const noexcept;
  double steer_rate_radps(double t_s) const noexcept;  // d steer / dt, analytic
  double brake_n(double t_s) const noexcept;

  double steer_start_s() const noexcept { return steer_start_s_; }
  double steer_end_s() const noexcept { return steer_end_s_; }
  // Knot k = 0..N+1 (0 and N+1 are the zero-valued ends).
  double steer_knot_s(std::size_t k) const noexcept { return knot_times_s_[k]; }
  std::span<const double> steer_knot_values_rad() const noexcept { return knot_values_rad_; }  // N + 2 values
  double brake_start_s() const noexcept { return brake_start_s_; }
  double brake_full_s() const noexcept { return brake_full_s_; }
  double brake_release_s() const noexcept { return brake_release_start_s_; }
  double brake_zero_s() const noexcept { return brake_release_start_s_ + brake_release_duration_s_; }
  double brake_peak_n() const noexcept { return brake_peak_n_; }

  // The same inputs on a clock that starts `offset_s` later:
  // shifted(d).steer_rad(t) == steer_rad(t + d), and so for the brake (what
  // a case started mid-manoeuvre at d goes on with).
  Manoeuvre shifted(double offset_s) const;

 private:
  friend Manoeuvre decode(std::span<const double> genes, const EncodingSettings& settings);
  struct ValueSlope {
    double value;
    double slope_per_s;
  };
  ValueSlope steer_local(double t_s) const noexcept;  // t_s strictly inside the window
  void fit_steer();                                   // the curve through knot_values_rad_
  void balance_steer(SteerBalance balance, double steer_max_rad);
  // The initial steer's blend into the window, h(u) at u = (t − start) / window.
  double blend(double t_s) const noexcept;
  // ∫ δ dt and ∫ t δ dt over the window.
  std::array<double, 2> steer_moments() const noexcept;

  SteerShape shape_ = SteerShape::clamped_spline;
  double steer_start_s_ = 0.0, steer_end_s_ = 0.0;
  double inv_knot_spacing_ = 0.0;     // 1/s, uniform spline segments
  std::vector<double> knot_times_s_;  // N + 2, both ends included
  double inv_window_ = 0.0;           // 1/s, polynomial's local variable
  std::size_t segments_ = 0;
  std::vector<double> knot_values_rad_;
  std::vector<double> coefficients_;  // spline: 4 per segment, local u in [0,1]; polynomial: Newton coefficients
  std::vector<double> nodes_;         // polynomial: Newton nodes in local u

  double brake_start_s_ = 0.0, brake_full_s_ = 0.0, brake_release_start_s_ = 0.0;
  double brake_release_duration_s_ = 0.0;
  double inv_ramp_s_ = 0.0, inv_release_s_ = 0.0;  // 0 = step
  double brake_peak_n_ = 0.0;
  double initial_steer_rad_ = 0.0, initial_brake_n_ = 0.0;
};

// The names of the encoding's choices (settings files, options, datasets),
// each in its enum's order; parse_* throws InputError naming `where` and the
// names there are.
std::vector<std::string_view> steer_shape_names();  // spline, polynomial
std::string_view to_string(SteerShape s);
SteerShape parse_steer_shape(std::string_view name, std::string_view where);
std::vector<std::string_view> steer_balance_names();  // none, lane
std::string_view to_string(SteerBalance b);
SteerBalance parse_steer_balance(std::string_view name, std::string_view where);

// The manoeuvre a gene vector means. Genes are repaired first (on a copy), so
// decode(g) == decode(repaired g).
Manoeuvre decode(std::span<const double> genes, const EncodingSettings& settings);

}  // namespace swerve
