#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "generator/vehicle/double_track.hpp"
#include "generator/vehicle/point_model.hpp"
#include "generator/vehicle/single_track.hpp"

namespace swerve {

enum class Model { single_track, double_track, point };

std::string_view to_string(Model m);
std::vector<std::string_view> model_names();  // every model's name, in the order of the enum
std::string model_choices();                  // the same as prose: "single-track, double-track or point"
Model parse_model(std::string_view name, std::string_view where);  // throws InputError

// The chosen model's derivative, for any lane type.
template <class T>
BasicState<T> model_derivative(Model m, const BasicState<T>& s, const BasicInput<T>& u, const ModelParams& p,
                               BasicForces<T>* forces = nullptr) {
  switch (m) {
    case Model::double_track: return double_track_derivative(s, u, p, forces);
    case Model::point: return point_derivative(s, u, p, forces);
    case Model::single_track: break;
  }
  return derivative(s, u, p, forces);
}

}  // namespace swerve
