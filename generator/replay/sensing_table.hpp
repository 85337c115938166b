#pragma once
// Every setting of a grid's [sensing] section (rows as in
// generator/util/setting.hpp), in the order a replay file's
// replay_settings_json stores them under "sensing", with `swerve replay`'s
// option where it has one. The defaults are SensingSettings{}'s: exact
// sensing. Read by the grid reader, validate(SensingSettings), the replay
// file, `swerve replay`'s options and `swerve settings`.
#include "generator/replay/sensing.hpp"
#include "generator/util/setting.hpp"

namespace swerve {

// A walk that only reads walks a copy.
template <class V>
void visit_sensing_settings(SensingSettings& s, V&& v) {
  const auto in = NumberCheck::between;
  const auto sensing = rows_of(v, "sensing", "sensing");
  sensing("obstacle_noise", "",
          "obstacle track noise as a multiple of the obstacle_sigma_* standard deviations (0: exact)", in(0.0, 100.0),
          s.obstacle_noise, "--obstacle-noise");
  v(SettingInfo{"sensing", "obstacle_sigma_x_m", "sensing.obstacle_sigmas", "x_m", "m",
                "the track's standard deviation along the road at obstacle_noise 1 (a radar's range)",
                NumberCheck::non_negative()},
    s.obstacle_sigmas.x_m);
  v(SettingInfo{"sensing", "obstacle_sigma_y_m", "sensing.obstacle_sigmas", "y_m", "m",
                "the track's standard deviation across the road at obstacle_noise 1 (a camera's lateral position)",
                NumberCheck::non_negative()},
    s.obstacle_sigmas.y_m);
  v(SettingInfo{"sensing", "obstacle_sigma_speed_mps", "sensing.obstacle_sigmas", "speed_mps", "m/s",
                "the track's speed standard deviation at obstacle_noise 1 (a radar's range rate)",
                NumberCheck::non_negative()},
    s.obstacle_sigmas.speed_mps);
  sensing("obstacle_latency_s", "s", "the obstacle track reports the obstacle as it was this long ago", in(0.0, 2.0),
          s.obstacle_latency_s, "--obstacle-latency-s");
  sensing("friction_bias", "",
          "the controller's friction estimate starts at (1 + bias) times the surface's peak mu (bias in (-1, 1))",
          NumberCheck{-1.0, 1.0, true, true}, s.friction_bias, "--friction-bias");
  sensing("nominal_tyres", "",
          "the controller assumes the default car's tyre shape (Pacejka B, C, E), not the simulated car's", {},
          s.nominal_tyres, "--nominal-tyres");
  sensing("estimate_lead_decel", "",
          "the controller estimates the lead's deceleration from the sensed speeds instead of being told", {},
          s.estimate_lead_decel, "--estimate-lead-decel");
  sensing("decel_filter_time_constant_s", "s",
          "time constant of the estimate's low-pass filter on the differentiated speed", NumberCheck{0.0, 10.0, true},
          s.decel_filter_time_constant_s);
}

}  // namespace swerve
