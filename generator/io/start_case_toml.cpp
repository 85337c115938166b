#include "generator/io/start_case_toml.hpp"

#include <fmt/format.h>

#include <cmath>

#include "generator/io/toml_reader.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace {

CaseSpec read_case(const toml::table& root, const std::string& file) {
  TomlSection top(root, "", file);
  CaseSpec c;
  double speed_kmh = 0.0;
  if (!top.has("speed_kmh")) top.fail("speed_kmh", "missing");
  top.read("speed_kmh", speed_kmh, NumberCheck::between(1.0, 250.0));
  c.speed_mps = speed_kmh / 3.6;
  std::string surface = "dry";
  top.read("surface", surface);
  c.surface = parse_surface(surface, file + ": key 'surface'");

  std::optional<TomlSection> obstacle = top.section("obstacle");
  if (!obstacle) top.fail("obstacle", "missing (the obstacle as of now)");
  Obstacle& o = c.obstacle;
  if (!obstacle->has("gap_m")) obstacle->fail("gap_m", "missing");
  obstacle->read("gap_m", o.gap_m, NumberCheck::between(-1000.0, 1000.0));
  double obstacle_kmh = 0.0;
  obstacle->read("speed_kmh", obstacle_kmh, NumberCheck::between(0.0, 250.0));
  o.speed_mps = obstacle_kmh / 3.6;
  obstacle->read("decel_mps2", o.decel_mps2, NumberCheck::between(0.0, 20.0));
  obstacle->read("offset_m", o.lateral_offset_m, NumberCheck::between(-5.0, 5.0));
  obstacle->read("length_m", o.length_m, {0.0, 30.0, true});
  obstacle->read("width_m", o.width_m, {0.0, 5.0, true});
  obstacle->finish();

  StartState st;
  State& x = st.vehicle.state;
  std::optional<TomlSection> ego = top.section("ego");
  if (!ego) top.fail("ego", "missing (the car's state now)");
  if (!ego->has("vx_mps")) ego->fail("vx_mps", "missing");
  ego->read("y_m", x.y_m, NumberCheck::between(-100.0, 100.0));
  ego->read("psi_rad", x.psi_rad, NumberCheck::between(-1.5, 1.5));
  ego->read("vx_mps", x.vx_mps, NumberCheck::between(0.05, 250.0 / 3.6));
  ego->read("vy_mps", x.vy_mps, NumberCheck::between(-50.0, 50.0));
  ego->read("r_radps", x.r_radps, NumberCheck::between(-10.0, 10.0));
  ego->read("steer_rad", st.vehicle.applied.steer_rad, NumberCheck::between(-1.0, 1.0));
  ego->read("brake_n", st.vehicle.applied.brake_n, NumberCheck::between(0.0, 1e6));
  ego->finish();

  if (std::optional<TomlSection> acc = top.section("accrued")) {
    AccruedMetrics& a = st.accrued;
    acc->read("elapsed_s", a.elapsed_s, NumberCheck::between(0.0, 120.0));
    acc->read("min_clearance_m", a.min_clearance_m);
    acc->read("max_overlap_area_m2", a.max_overlap_area_m2, NumberCheck::between(0.0, 100.0));
    acc->read("max_road_excess_m", a.max_road_excess_m);
    acc->read("peak_ay_mps2", a.peak_ay_mps2, NumberCheck::between(0.0, 1000.0));
    acc->read("peak_beta_rad", a.peak_beta_rad, NumberCheck::between(0.0, 4.0));
    acc->read("time_other_lane_s", a.time_other_lane_s, NumberCheck::between(0.0, 120.0));
    if (a.time_other_lane_s > a.elapsed_s)
      acc->fail("time_other_lane_s", fmt::format("is longer than elapsed_s ({:g} s)", a.elapsed_s));
    acc->finish();
  }
  top.finish();
  c.start = st;
  try {
    validate(c);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  }
  return c;
}

// Full precision, and TOML's own spelling of the infinities.
std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.17g}", v);
}

}  // namespace

CaseSpec read_start_case(const std::string& path) { return read_case(parse_toml_file(path), path); }

CaseSpec parse_start_case(std::string_view text, const std::string& name) {
  return read_case(parse_toml_text(text, name), name);
}

std::string start_case_toml(const CaseSpec& c) {
  const StartState st = c.start.value_or(StartState{lane_start(c.speed_mps), {}});
  const Obstacle& o = c.obstacle;
  const State& x = st.vehicle.state;
  const AccruedMetrics& a = st.accrued;
  std::string out;
  out += fmt::format("speed_kmh = {}\nsurface = \"{}\"\n\n", number(c.speed_mps * 3.6), to_string(c.surface));
  out += fmt::format(
      "[obstacle]\ngap_m = {}\nspeed_kmh = {}\ndecel_mps2 = {}\noffset_m = {}\nlength_m = {}\nwidth_m = {}\n\n",
      number(o.gap_m), number(o.speed_mps * 3.6), number(o.decel_mps2), number(o.lateral_offset_m), number(o.length_m),
      number(o.width_m));
  out += fmt::format(
      "[ego]\ny_m = {}\npsi_rad = {}\nvx_mps = {}\nvy_mps = {}\nr_radps = {}\nsteer_rad = {}\nbrake_n = {}\n\n",
      number(x.y_m), number(x.psi_rad), number(x.vx_mps), number(x.vy_mps), number(x.r_radps),
      number(st.vehicle.applied.steer_rad), number(st.vehicle.applied.brake_n));
  out += fmt::format(
      "[accrued]\nelapsed_s = {}\nmin_clearance_m = {}\nmax_overlap_area_m2 = {}\nmax_road_excess_m = {}\n"
      "peak_ay_mps2 = {}\npeak_beta_rad = {}\ntime_other_lane_s = {}\n",
      number(a.elapsed_s), number(a.min_clearance_m), number(a.max_overlap_area_m2), number(a.max_road_excess_m),
      number(a.peak_ay_mps2), number(a.peak_beta_rad), number(a.time_other_lane_s));
  return out;
}

}  // namespace swerve
