// The controller's features: side normalisation mirrors exactly, nothing
// depends on the clock, and the side rule picks the wider corridor.
#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>

#include "fuzzy/controller/features.hpp"

namespace fz = swerve::fuzzy;
using swerve::Obstacle;
using swerve::Scenario;
using swerve::State;
using swerve::VehicleParams;

namespace {

// A dry-shaped tyre curve with peak friction mu.
swerve::TyreParams grip(double mu) { return {10.0, 1.9, mu, 0.97}; }

Scenario moving_scenario(double offset_m) {
  return {.speed_mps = 25.0,
          .obstacle = Obstacle{.gap_m = 40.0, .lateral_offset_m = offset_m, .speed_mps = 12.0, .decel_mps2 = 2.0}};
}

State some_state() {
  State s;
  s.x_m = 17.0;
  s.y_m = 0.8;
  s.psi_rad = 0.07;
  s.vx_mps = 23.0;
  s.vy_mps = -0.4;
  s.r_radps = 0.1;
  return s;
}

State mirrored(State s) {
  s.y_m = -s.y_m;
  s.psi_rad = -s.psi_rad;
  s.vy_mps = -s.vy_mps;
  s.r_radps = -s.r_radps;
  return s;
}

}  // namespace

TEST_CASE("features: a mirrored case gives the same side-normalised features", "[fuzzy][fit]") {
  const VehicleParams v;
  const Scenario left = moving_scenario(0.3), right = moving_scenario(-0.3);
  const State s = some_state();
  const auto fl = fz::features(s, swerve::sense_obstacle(left, v, 1.3), left.road, v, grip(0.82), fz::Side::left);
  const auto fr =
      fz::features(mirrored(s), swerve::sense_obstacle(right, v, 1.3), right.road, v, grip(0.82), fz::Side::right);
  for (std::size_t i = 0; i < fz::feature_count; ++i) {
    INFO(fz::feature_names[i]);
    // The road is not symmetric (the other lane is on the left): the free
    // corridor's middle, lateral_error_m's target (and so stopping_error_m),
    // differs between the sides.
    if (fz::feature_names[i] == "lateral_error_m" || fz::feature_names[i] == "stopping_error_m") continue;
    CHECK(fr[i] == Approx(fl[i]).margin(1e-12));
  }
  // Unnormalised (same side), the lateral features change sign.
  const auto fr_left =
      fz::features(mirrored(s), swerve::sense_obstacle(right, v, 1.3), right.road, v, grip(0.82), fz::Side::left);
  CHECK(fr_left[2] == Approx(-fl[2]));
  CHECK(fr_left[3] == Approx(-fl[3]));
  CHECK(fr_left[4] == Approx(-fl[4]));
  CHECK(fr_left[7] == Approx(-fl[7]));
  CHECK(fr_left[0] == Approx(fl[0]));
  // Outputs map back mirrored.
  CHECK(fz::to_input(0.1, 500.0, fz::Side::left).steer_rad == 0.1);
  CHECK(fz::to_input(0.1, 500.0, fz::Side::right).steer_rad == -0.1);
  CHECK(fz::to_input(0.1, -3.0, fz::Side::right).brake_n == 0.0);
}

TEST_CASE("features: no dependence on the time since the start", "[fuzzy][fit]") {
  // The same physical situation reached from different starts: the case
  // started dt earlier with the obstacle correspondingly further away, and
  // the whole world translated along x. Features must be equal.
  const VehicleParams v;
  Scenario a;
  Obstacle o;
  o.gap_m = 30.0;
  o.speed_mps = 10.0;  // constant speed, so an earlier start is the same world
  a.obstacle = o;
  const double t = 2.0, dt = 1.5;
  Scenario b = a;
  b.obstacle->gap_m = o.gap_m - o.speed_mps * dt;  // obstacle was dt earlier at this position
  State s = some_state();
  const auto fa = fz::features(s, swerve::sense_obstacle(a, v, t), a.road, v, grip(1.0), fz::Side::left);
  const auto fb = fz::features(s, swerve::sense_obstacle(b, v, t + dt), b.road, v, grip(1.0), fz::Side::left);
  State shifted = s;
  shifted.x_m += 123.0;
  Scenario c = a;
  c.obstacle->gap_m += 123.0;
  const auto fc = fz::features(shifted, swerve::sense_obstacle(c, v, t), c.road, v, grip(1.0), fz::Side::left);
  for (std::size_t i = 0; i < fz::feature_count; ++i) {
    INFO(fz::feature_names[i]);
    CHECK(fb[i] == Approx(fa[i]).margin(1e-9));
    CHECK(fc[i] == Approx(fa[i]).margin(1e-9));
  }
  // The gap keeps falling past the obstacle, so a controller knows to return.
  State past = s;
  past.x_m = 200.0;
  CHECK(fz::features(past, swerve::sense_obstacle(a, v, t), a.road, v, grip(1.0), fz::Side::left)[0] < 0.0);
}

TEST_CASE("features: side rule takes the wider corridor, left on ties", "[fuzzy][fit]") {
  const VehicleParams v;
  CHECK(fz::evasion_side(moving_scenario(0.0), v) == fz::Side::left);
  CHECK(fz::evasion_side(moving_scenario(0.6), v) == fz::Side::left);  // right corridor 1.45 m < a car
  CHECK(fz::evasion_side(moving_scenario(-0.6), v) == fz::Side::left);
  CHECK(fz::evasion_side(moving_scenario(3.5), v) == fz::Side::right);  // obstacle in the other lane
  Scenario none;
  CHECK(fz::evasion_side(none, v) == fz::Side::left);
  const auto f =
      fz::features(some_state(), swerve::sense_obstacle(none, v, 0.0), none.road, v, grip(1.0), fz::Side::left);
  CHECK(f[0] == fz::no_obstacle_gap_m);
  CHECK(f[1] == Approx(23.0 * std::cos(0.07) + 0.4 * std::sin(0.07)));
}

namespace {

// Ego at the origin of its lane, straight, at `speed`; a stopped obstacle `gap_m` ahead.
State straight_at(double speed_mps) {
  State s;
  s.vx_mps = speed_mps;
  return s;
}

Scenario obstacle_ahead(double gap_m, double offset_m, double speed_mps = 0.0, double decel_mps2 = 0.0) {
  Scenario sc;
  Obstacle o;
  o.gap_m = gap_m;
  o.lateral_offset_m = offset_m;
  o.speed_mps = speed_mps;
  o.decel_mps2 = decel_mps2;
  sc.obstacle = o;
  return sc;
}

std::size_t index_of(std::string_view name) {
  const std::size_t k = fz::feature_index(name);
  REQUIRE(k < fz::feature_count);
  return k;
}

}  // namespace

TEST_CASE("features: the braking ratio is v^2 / (2 (gap - margin) mu g)", "[fuzzy][fit]") {
  const VehicleParams v;
  const double mu = 0.82, speed = 25.0, gap = 40.0;
  const Scenario sc = obstacle_ahead(gap, 0.0);
  const auto f =
      fz::features(straight_at(speed), swerve::sense_obstacle(sc, v, 0.0), sc.road, v, grip(mu), fz::Side::left);
  const double want = speed * speed / (2.0 * (gap - fz::feature_clearance_margin_m) * mu * v.gravity_mps2);
  CHECK(f[index_of("brake_ratio")] == Approx(want).epsilon(1e-12));
  CHECK(f[index_of("time_to_collision_s")] == Approx(gap / speed).epsilon(1e-12));
  // A moving obstacle: the closing speed counts.
  const Scenario slow = obstacle_ahead(gap, 0.0, 10.0);
  const auto g =
      fz::features(straight_at(speed), swerve::sense_obstacle(slow, v, 0.0), slow.road, v, grip(mu), fz::Side::left);
  CHECK(g[index_of("brake_ratio")] == Approx(15.0 * 15.0 / (2.0 * (gap - 0.2) * mu * v.gravity_mps2)).epsilon(1e-12));
  CHECK(g[index_of("time_to_collision_s")] == Approx(gap / 15.0).epsilon(1e-12));
  // A braking lead: the ego must stop within the lead's stopping point, which here needs more than the relative answer.
  const Scenario braking = obstacle_ahead(gap, 0.0, 10.0, 6.0);
  const auto b = fz::features(straight_at(speed), swerve::sense_obstacle(braking, v, 0.0), braking.road, v, grip(mu),
                              fz::Side::left);
  const double both_stop = speed * speed / (2.0 * (gap - 0.2 + 10.0 * 10.0 / (2.0 * 6.0)));
  REQUIRE(both_stop > 15.0 * 15.0 / (2.0 * (gap - 0.2)));
  CHECK(b[index_of("brake_ratio")] == Approx(both_stop / (mu * v.gravity_mps2)).epsilon(1e-12));
  // Opening: nothing to brake for; within the margin: capped.
  const auto away =
      fz::features(straight_at(5.0), swerve::sense_obstacle(slow, v, 0.0), slow.road, v, grip(mu), fz::Side::left);
  CHECK(away[index_of("brake_ratio")] == 0.0);
  CHECK(away[index_of("time_to_collision_s")] == fz::time_to_collision_cap_s);
  State close = straight_at(speed);
  close.x_m = gap - 0.1;
  CHECK(fz::features(close, swerve::sense_obstacle(sc, v, 0.0), sc.road, v, grip(mu),
                     fz::Side::left)[index_of("brake_ratio")] == fz::brake_ratio_cap);
}

TEST_CASE("features: a brake that builds up over tau takes what the build-up costs full braking off the room",
          "[fuzzy][fit]") {
  // The loss against an integrated first-order build-up from a share s of full braking.
  for (const auto& [speed, decel, tau, share] : {std::tuple{16.67, 9.81, 0.15, 0.0}, std::tuple{22.2, 8.0, 0.15, 0.0},
                                                 std::tuple{5.0, 2.9, 0.15, 0.3}, std::tuple{30.0, 0.98, 0.3, 0.5}}) {
    double v = speed, x = 0.0, t = 0.0;
    const double dt = 1e-5;
    while (v > 0.0) {
      v -= decel * (1.0 - (1.0 - share) * std::exp(-t / tau)) * dt;
      x += v * dt;
      t += dt;
    }
    const double loss = x - speed * speed / (2.0 * decel);
    CHECK(fz::build_up_loss_m(speed, decel, {(1.0 - share) * tau, tau}) == Approx(loss).margin(2e-3));
  }
  CHECK(fz::build_up_loss_m(20.0, 8.0, {}) == 0.0);
  CHECK(fz::build_up_loss_m(0.01, 8.0, {0.15, 0.15}) == 0.0);  // a stop shorter than tau costs nothing here

  const VehicleParams v;
  const double mu = 0.82, speed = 25.0, gap = 40.0, tau = 0.15, room = gap - fz::feature_clearance_margin_m;
  const double a = mu * v.gravity_mps2;
  const auto ratio = [&](const Scenario& sc, double lag, double at_x = 0.0) {
    State s = straight_at(speed);
    s.x_m = at_x;
    return fz::features(s, swerve::sense_obstacle(sc, v, 0.0), sc.road, v, grip(mu), fz::Side::left,
                        {lag, tau})[index_of("brake_ratio")];
  };
  const auto loss = [&](double closing) { return tau * (closing - a * 0.5 * tau); };  // nothing built up yet
  const Scenario stopped = obstacle_ahead(gap, 0.0);
  CHECK(ratio(stopped, tau) == Approx(speed * speed / (2.0 * (room - loss(speed)) * a)));
  CHECK(ratio(stopped, tau) > ratio(stopped, 0.5 * tau));
  CHECK(ratio(stopped, 0.5 * tau) > ratio(stopped, 0.0));
  // A slower lead: the closing speed's loss.
  const Scenario slow = obstacle_ahead(gap, 0.0, 10.0);
  CHECK(ratio(slow, tau) == Approx(15.0 * 15.0 / (2.0 * (room - loss(15.0)) * a)));
  // A braking lead: the ego's own.
  const Scenario braking = obstacle_ahead(gap, 0.0, 10.0, 6.0);
  CHECK(ratio(braking, tau) == Approx(speed * speed / (2.0 * (room - loss(speed) + 10.0 * 10.0 / (2.0 * 6.0)) * a)));
  // Where the build-up alone would use the room up, no braking helps: capped (not negative).
  CHECK(ratio(stopped, tau, room - 0.5 * loss(speed)) == fz::brake_ratio_cap);
}

TEST_CASE("features: clearance needed, phase and the lateral target", "[fuzzy][fit]") {
  const VehicleParams v;
  const double offset = 0.3;
  const Scenario sc = obstacle_ahead(30.0, offset);
  State s = straight_at(20.0);
  s.y_m = 0.7;
  const auto ob = swerve::sense_obstacle(sc, v, 0.0);
  const auto f = fz::features(s, ob, sc.road, v, grip(1.0), fz::Side::left);
  // The car's right side must reach the obstacle's left edge + margin.
  const double edge = offset + 0.5 * 1.8;
  CHECK(f[index_of("clearance_needed_m")] == Approx(edge + 0.2 + 0.5 * v.body_width_m - 0.7).epsilon(1e-12));
  CHECK(f[index_of("phase")] == 0.0);
  // Before the obstacle the target is the free corridor's middle (obstacle edge to the left road edge at 5.25 m).
  CHECK(f[index_of("lateral_error_m")] == Approx(0.5 * (edge + 5.25) - 0.7).epsilon(1e-12));
  // Alongside: front past the obstacle's rear, rear not past its front.
  State along = s;
  along.x_m = 30.0 + v.cg_to_front_bumper_m() + 1.0;
  CHECK(fz::features(along, ob, sc.road, v, grip(1.0), fz::Side::left)[index_of("phase")] == 1.0);
  // Past (rear beyond the obstacle's front + margin): back to the ego lane centre.
  State past = s;
  past.x_m = v.cg_to_front_bumper_m() + 30.0 + 4.5 + 0.2 + v.cg_to_rear_bumper_m() + 0.01;
  const auto p = fz::features(past, ob, sc.road, v, grip(1.0), fz::Side::left);
  CHECK(p[index_of("phase")] == 2.0);
  CHECK(p[index_of("lateral_error_m")] == Approx(-0.7).epsilon(1e-12));
  // A right evasion measures towards the right edge (side-normalised).
  const Scenario left_ob = obstacle_ahead(30.0, 3.5);
  State r = s;
  r.y_m = -0.4;
  const auto fr = fz::features(r, swerve::sense_obstacle(left_ob, v, 0.0), left_ob.road, v, grip(1.0), fz::Side::right);
  const double edge_r = -3.5 + 0.9;  // the obstacle's right edge, mirrored
  CHECK(fr[index_of("clearance_needed_m")] == Approx(edge_r + 0.2 + 0.5 * v.body_width_m - 0.4).epsilon(1e-12));
  CHECK(fr[index_of("lateral_error_m")] == Approx(0.5 * (edge_r + 1.75) - 0.4).epsilon(1e-12));
}

TEST_CASE("features: clear ratio, stopping error and turn ratio", "[fuzzy][fit]") {
  const VehicleParams v;
  const swerve::TyreParams snow{5.0, 2.0, 0.3, 1.0};
  const double mu_g = 0.3 * v.gravity_mps2, gap = 30.0, speed = 20.0;
  const Scenario sc = obstacle_ahead(gap, 0.0);
  const auto ob = swerve::sense_obstacle(sc, v, 0.0);
  State s = straight_at(speed);
  s.y_m = 0.4;
  s.vy_mps = 0.5;  // straight ahead, so dY/dt = vy
  s.r_radps = 0.1;
  const auto f = fz::features(s, ob, sc.road, v, snow, fz::Side::left);
  const double c = f[index_of("clearance_needed_m")], t = gap / speed;
  // Constant lateral acceleration that reaches the clearance in time, given the lateral speed already there.
  CHECK(f[index_of("clear_ratio")] == Approx(2.0 * (c - 0.5 * t) / (t * t * mu_g)).epsilon(1e-12));
  // Stopping the lateral motion after the car's reaction (0.2 s + 3 v / (g B C D)) at a fifth of mu g.
  const double react = 0.2 + 3.0 * speed / (v.gravity_mps2 * 5.0 * 2.0 * 0.3);
  CHECK(f[index_of("stopping_error_m")] ==
        Approx(f[index_of("lateral_error_m")] - 0.5 * (react + 0.5 / (2.0 * 0.2 * mu_g))).epsilon(1e-12));
  CHECK(f[index_of("turn_ratio")] == Approx(speed * 0.1 / mu_g).epsilon(1e-12));
  // Moving sideways fast enough to clear without more: the clear ratio says how much may be taken back (< 0).
  State fast = s;
  fast.vy_mps = 2.0 * c / t;
  CHECK(fz::features(fast, ob, sc.road, v, snow, fz::Side::left)[index_of("clear_ratio")] ==
        Approx(-2.0 * c / (t * t * mu_g)).epsilon(1e-9));
  // Heading away from the obstacle, the near side's front-axle point is what must clear: it is
  // l_f sin(psi) further out than the CG's side (less the width's cos(psi) tilt), so less is needed.
  State headed = s;
  headed.psi_rad = 0.2;
  const auto h = fz::features(headed, ob, sc.road, v, snow, fz::Side::left);
  const double u = h[index_of("lateral_speed_mps")], th = gap / h[index_of("closing_speed_mps")];
  const double c_axle = h[index_of("clearance_needed_m")] - v.cg_to_front_axle_m * std::sin(0.2) +
                        0.5 * v.body_width_m * (std::cos(0.2) - 1.0);
  CHECK(h[index_of("clearance_needed_m")] == Approx(c).epsilon(1e-12));  // the CG's side: heading does not count
  CHECK(h[index_of("clear_ratio")] == Approx(2.0 * (c_axle - u * th) / (th * th * mu_g)).epsilon(1e-12));
  CHECK(c_axle < c - 0.2);
  // Alongside and not clear: capped; clear or past: no constraint.
  State along = s;
  along.x_m = gap + v.cg_to_front_bumper_m() + 1.0;
  CHECK(fz::features(along, ob, sc.road, v, snow, fz::Side::left)[index_of("clear_ratio")] == fz::brake_ratio_cap);
  along.y_m = 3.0;
  CHECK(fz::features(along, ob, sc.road, v, snow, fz::Side::left)[index_of("clear_ratio")] == -fz::brake_ratio_cap);
  // A right evasion mirrors the turn.
  State m = s;
  m.r_radps = -0.1;
  CHECK(fz::features(m, ob, sc.road, v, snow, fz::Side::right)[index_of("turn_ratio")] ==
        Approx(f[index_of("turn_ratio")]));
}

TEST_CASE("features: output scales are the friction-limited steer angle and mu m g", "[fuzzy][fit]") {
  const VehicleParams v;
  const auto k = fz::output_scales(30.0, 0.82, 0.05, v);
  CHECK(k.steer_rad == Approx(v.wheelbase_m() * 0.82 * v.gravity_mps2 / 900.0 + 0.05).epsilon(1e-12));
  CHECK(k.brake_n == Approx(0.82 * v.mass_kg * v.gravity_mps2).epsilon(1e-12));
  CHECK(fz::output_scales(0.0, 1.0, 0.1, v).steer_rad == fz::steer_scale_cap_rad);  // standing: the actuator's angle
}
