#pragma once
// Runs many vehicles of one case side by side (an optimiser's population):
// the state lives in lane arrays and one SIMD kernel advances them all; the
// per-vehicle parts (commands, actuator limits, stop, observation) stay scalar
// and are the same code as the scalar Simulator's.
//
// A Client provides
//   Input command(std::size_t member, double t_s);      // driver wish at t_s
//   bool  observe(std::size_t member, const LaneSample&); // false: member done
//   void  finish(std::size_t member, const LaneSample&);  // state at its end
#include <algorithm>
#include <cmath>
#include <vector>

#include "generator/sim/actuators.hpp"
#include "generator/sim/batch_lanes.hpp"
#include "generator/sim/simulator.hpp"

namespace swerve {

struct LaneSample {
  double t_s;
  State state;
  Input applied;   // at the road wheels
  double ay_mps2;  // body-frame lateral acceleration (NaN in finish())
  bool stopped;
};

class BatchRunner {
 public:
  // Every member starts as Simulator's does (simulator.hpp).
  BatchRunner(Model model, const VehicleConfig& cfg, Surface surface, double cruise_speed_mps, double step_s,
              const std::optional<VehicleStart>& start = {}, LaneKernel kernel = lane_kernel());

  double step_s() const { return step_s_; }
  const ModelParams& params() const { return params_; }
  double brake_max_n() const { return actuator_model_.brake_max_n; }

  // Simulates members [0, count) for up to `steps` steps each, or until the
  // client says a member is done. The members stream through one register
  // of lanes (the kernel's width; one beat two and three on grids/band.toml's
  // slice, docs/studies/2026-12-24-lane-streaming.md): when one is done, the
  // next member takes its lane, so a member cut early frees its lane for
  // another instead of idling beside the longest-lived one. A member's
  // results depend only on its own commands, never on which lane it ran in,
  // beside whom, or on the kernel.
  template <class Client>
  void run(std::size_t count, std::size_t steps, Client& client);

 private:
  // Sizes the lane arrays to `lanes`.
  void reset(std::size_t lanes);
  // Puts lane l at the start (the state, the wheels, the actuator).
  void start_lane(std::size_t l);
  LaneSample sample(std::size_t i, double t_s, double ay) const;

  Model model_;
  ModelParams params_;
  double step_s_;
  VehicleStart start_;
  ActuatorModel actuator_model_;
  LaneKernel kernel_;
  std::vector<double> x_, y_, psi_, vx_, vy_, r_, steer0_, brake0_, steer1_, brake1_, ay_;
  std::vector<Actuator> actuators_;
  std::vector<unsigned char> stopped_;
};

template <class Client>
void BatchRunner::run(std::size_t count, std::size_t steps, Client& client) {
  const std::size_t lanes = kernel_.width;
  reset(lanes);
  std::vector<State> before(lanes);
  // Each lane's member (count: none) and the steps it has taken.
  std::vector<std::size_t> member(lanes, count), taken(lanes, 0);
  std::size_t next = 0, occupied = 0;
  auto load = [&](std::size_t l) {
    start_lane(l);
    member[l] = next < count ? next++ : count;
    taken[l] = 0;
    if (member[l] != count) ++occupied;
  };
  if (steps == 0) {  // every member ends where it starts
    for (std::size_t i = 0; i < count; ++i) {
      start_lane(0);
      client.finish(i, sample(0, 0.0, std::nan("")));
    }
    return;
  }
  for (std::size_t l = 0; l < lanes; ++l) load(l);
  const LaneBlock block{x_.data(), y_.data(), psi_.data(), vx_.data(), vy_.data(), r_.data()};
  const LaneInputs inputs{steer0_.data(), brake0_.data(), steer1_.data(), brake1_.data()};
  const double t_final = static_cast<double>(steps) * step_s_;
  while (occupied > 0) {
    for (std::size_t l = 0; l < lanes; ++l) {
      before[l] = {x_[l], y_[l], psi_[l], vx_[l], vy_[l], r_[l]};
      const Input wish =
          member[l] != count ? client.command(member[l], static_cast<double>(taken[l] + 1) * step_s_) : Input{};
      const Input next_input = actuators_[l].step(actuator_model_, wish, {steer0_[l], brake0_[l]});
      steer1_[l] = next_input.steer_rad;
      brake1_[l] = next_input.brake_n;
    }
    kernel_.step(model_, params_, step_s_, lanes, block, inputs, ay_.data());
    for (std::size_t l = 0; l < lanes; ++l) {
      if (stopped_[l]) {  // a car at rest stays where it stopped
        x_[l] = before[l].x_m, y_[l] = before[l].y_m, psi_[l] = before[l].psi_rad;
        vx_[l] = vy_[l] = r_[l] = 0.0;
        ay_[l] = 0.0;
      }
      const std::size_t i = member[l];
      bool done = false;
      if (i != count) {
        const double t_begin = static_cast<double>(taken[l]) * step_s_;
        LaneSample s{t_begin, before[l], {steer0_[l], brake0_[l]}, ay_[l], stopped_[l] != 0};
        if (!client.observe(i, s)) {
          client.finish(i, sample(l, static_cast<double>(taken[l] + 1) * step_s_, std::nan("")));
          done = true;
        }
      }
      if (!stopped_[l] && vx_[l] < stop_speed_mps) {
        stopped_[l] = 1;
        vx_[l] = vy_[l] = r_[l] = 0.0;
      }
      steer0_[l] = steer1_[l];
      brake0_[l] = brake1_[l];
      if (i == count) continue;
      if (!done && ++taken[l] == steps) {
        client.finish(i, sample(l, t_final, std::nan("")));
        done = true;
      }
      if (done) {
        --occupied;
        load(l);
      }
    }
  }
}

}  // namespace swerve
