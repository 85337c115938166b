#include "generator/sim/simulator.hpp"

#include <cmath>
#include <iterator>
#include <limits>

#include "generator/util/error.hpp"

namespace swerve {

namespace {
struct ModelName {
  Model model;
  std::string_view name;
};
constexpr ModelName model_table[] = {
    {Model::single_track, "single-track"}, {Model::double_track, "double-track"}, {Model::point, "point"}};
}  // namespace

std::string_view to_string(Model m) {
  for (const ModelName& n : model_table)
    if (n.model == m) return n.name;
  return "?";
}

std::vector<std::string_view> model_names() {
  std::vector<std::string_view> out;
  for (const ModelName& n : model_table) out.push_back(n.name);
  return out;
}

std::string model_choices() {
  std::string out;
  const std::size_t n = std::size(model_table);
  for (std::size_t i = 0; i < n; ++i)
    out += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string(model_table[i].name);
  return out;
}

Model parse_model(std::string_view name, std::string_view where) {
  for (const ModelName& n : model_table)
    if (n.name == name) return n.model;
  throw InputError(std::string(where) + ": unknown model '" + std::string(name) + "' (expected " + model_choices() +
                   ")");
}

ActuatorModel actuator_model(const VehicleConfig& cfg, double peak_friction, double step_s) {
  return {cfg.actuators.steer_max_rad,
          cfg.actuators.steer_rate_max_radps,
          resolved_brake_max_n(cfg.actuators, cfg.vehicle, cfg.switches, peak_friction),
          step_s,
          static_cast<std::size_t>(std::lround(cfg.actuators.delay_s / step_s)),
          lag_retained(cfg.actuators.steer_time_constant_s, step_s),
          lag_retained(cfg.actuators.brake_time_constant_s, step_s)};
}

Simulator::Simulator(Model model, const VehicleConfig& cfg, Surface surface, double cruise_speed_mps, double step_s,
                     const std::optional<VehicleStart>& start)
    : Simulator(model, cfg, surface, cruise_speed_mps, step_s, start.value_or(lane_start(cruise_speed_mps))) {}

Simulator::Simulator(Model model, const VehicleConfig& cfg, Surface surface, double cruise_speed_mps, double step_s,
                     const VehicleStart& start)
    : model_(model),
      params_(resolve_model_params(cfg, surface, cruise_speed_mps)),
      step_s_(step_s),
      actuator_model_(actuator_model(cfg, params_.tyre.D, step_s)),
      actuator_(actuator_model_, start.applied),
      state_(start.state),
      applied_(start.applied),
      stop_time_s_(std::numeric_limits<double>::quiet_NaN()) {}

void Simulator::step(const Input& command) {
  const Input next = actuator_.step(actuator_model_, command, applied_);
  if (!stopped_) {
    state_ = rk4_step(state_, applied_, next, step_s_, [this](const State& s, const Input& u, Forces* f) {
      return model_derivative(model_, s, u, params_, f);
    });
  }
  applied_ = next;
  ++steps_;
  if (!stopped_ && state_.vx_mps < stop_speed_mps) {
    stopped_ = true;
    stop_time_s_ = time_s();
    state_.vx_mps = state_.vy_mps = state_.r_radps = 0.0;
  }
}

Forces Simulator::forces(State* derivative_out) const {
  Forces f;
  State d = model_derivative(model_, state_, applied_, params_, &f);
  if (stopped_) {
    d = State{};
    f.ax_mps2 = f.ay_mps2 = 0.0;
  }
  if (derivative_out) *derivative_out = d;
  return f;
}

}  // namespace swerve
