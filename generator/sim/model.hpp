#pragma once
#include <string_view>

#include "generator/vehicle/point_model.hpp"
#include "generator/vehicle/single_track.hpp"

namespace swerve {

enum class Model { single_track, point };

std::string_view to_string(Model m);
Model parse_model(std::string_view name, std::string_view where);  // throws InputError

// The chosen model's derivative, for any lane type.
template <class T>
BasicState<T> model_derivative(Model m, const BasicState<T>& s, const BasicInput<T>& u, const SingleTrackParams& p,
                               BasicForces<T>* forces = nullptr) {
  return m == Model::point ? point_derivative(s, u, p, forces) : derivative(s, u, p, forces);
}

}  // namespace swerve
