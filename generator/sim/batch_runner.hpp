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
              const std::optional<VehicleStart>& start = {}, StepLanesFn kernel = step_lanes_kernel());

  double step_s() const { return step_s_; }
  const ModelParams& params() const { return params_; }
  double brake_max_n() const { return actuator_model_.brake_max_n; }

  // Simulates members [0, count) for up to `steps` steps, or until every member is done.
  template <class Client>
  void run(std::size_t count, std::size_t steps, Client& client);

 private:
  void reset(std::size_t count);
  LaneSample sample(std::size_t i, double t_s, double ay) const;

  Model model_;
  ModelParams params_;
  double step_s_;
  VehicleStart start_;
  ActuatorModel actuator_model_;
  StepLanesFn kernel_;
  std::vector<double> x_, y_, psi_, vx_, vy_, r_, steer0_, brake0_, steer1_, brake1_, ay_;
  std::vector<Actuator> actuators_;
  std::vector<unsigned char> stopped_, active_;
};

template <class Client>
void BatchRunner::run(std::size_t count, std::size_t steps, Client& client) {
  reset(count);
  const std::size_t n = x_.size();
  std::vector<State> before(count);
  std::size_t active = count;
  const LaneBlock block{x_.data(), y_.data(), psi_.data(), vx_.data(), vy_.data(), r_.data()};
  const LaneInputs inputs{steer0_.data(), brake0_.data(), steer1_.data(), brake1_.data()};
  for (std::size_t k = 1; k <= steps && active > 0; ++k) {
    const double t_end = static_cast<double>(k) * step_s_;
    for (std::size_t i = 0; i < count; ++i) {
      before[i] = {x_[i], y_[i], psi_[i], vx_[i], vy_[i], r_[i]};
      const Input wish = active_[i] ? client.command(i, t_end) : Input{};
      const Input next = actuators_[i].step(actuator_model_, wish, {steer0_[i], brake0_[i]});
      steer1_[i] = next.steer_rad;
      brake1_[i] = next.brake_n;
    }
    kernel_(model_, params_, step_s_, n, block, inputs, ay_.data());
    const double t_begin = static_cast<double>(k - 1) * step_s_;
    for (std::size_t i = 0; i < count; ++i) {
      if (stopped_[i]) {  // a car at rest stays where it stopped
        x_[i] = before[i].x_m, y_[i] = before[i].y_m, psi_[i] = before[i].psi_rad;
        vx_[i] = vy_[i] = r_[i] = 0.0;
        ay_[i] = 0.0;
      }
      if (active_[i]) {
        LaneSample s{t_begin, before[i], {steer0_[i], brake0_[i]}, ay_[i], stopped_[i] != 0};
        if (!client.observe(i, s)) {
          active_[i] = 0;
          --active;
          s = sample(i, t_end, std::nan(""));
          client.finish(i, s);
        }
      }
      if (!stopped_[i] && vx_[i] < stop_speed_mps) {
        stopped_[i] = 1;
        vx_[i] = vy_[i] = r_[i] = 0.0;
      }
      steer0_[i] = steer1_[i];
      brake0_[i] = brake1_[i];
    }
  }
  const double t_final = static_cast<double>(steps) * step_s_;
  for (std::size_t i = 0; i < count; ++i)
    if (active_[i]) client.finish(i, sample(i, t_final, std::nan("")));
}

}  // namespace swerve
