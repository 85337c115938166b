#pragma once
// A one-rule controller for the closed-loop tests: the same steer and brake
// fractions whatever it senses.
#include <fmt/format.h>

#include "fuzzy/engine/engine.hpp"
#include "fuzzy/io/fll.hpp"

namespace swerve::test {

inline fuzzy::Engine constant_controller(double steer_fraction, double brake_fraction) {
  return fuzzy::read_fll(fmt::format(R"(Engine: constant
InputVariable: brake_ratio
  range: 0 3
  term: always Trapezoid -inf -inf inf inf
OutputVariable: steer_fraction
  range: -1 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0
  term: s Triangle {0} {1} {2}
OutputVariable: brake_fraction
  range: -1 2
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0
  term: b Triangle {3} {4} {5}
RuleBlock: rules
  conjunction: Minimum
  implication: Minimum
  rule: if brake_ratio is always then steer_fraction is s and brake_fraction is b
)",
                                     steer_fraction - 0.1, steer_fraction, steer_fraction + 0.1, brake_fraction - 0.1,
                                     brake_fraction, brake_fraction + 0.1),
                         "constant.fll");
}

}  // namespace swerve::test
