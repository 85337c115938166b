#pragma once
// The engine as dependency-free C99 for an ECU: one header and one source,
// no heap, every table a fixed-size `static const` array, `double` or
// `float` arithmetic. The C code computes what Engine::process computes, in
// the same order (fuzzylite's 1e-6 comparisons, NaN-ignoring min/max, the
// centroid's midpoint rule over the same tabulated output terms), so in
// double it agrees with swerve's engine to rounding.
//
// Generated API, for a prefix P (the file's stem):
//   #define P_INPUTS n / P_OUTPUTS m; typedef double (or float) P_real;
//   P_state: the lock-previous memory, one per controller instance;
//   void P_restart(P_state*);             before the first call, and to forget
//   void P_process(const P_real in[P_INPUTS], P_real out[P_OUTPUTS], P_state*);
//   P_input_names[], P_output_names[], in the engine's order.
#include <string>
#include <string_view>

#include "fuzzy/engine/engine.hpp"

namespace swerve::fuzzy {

enum class CReal { float64, float32 };
// "double" or "float"; InputError naming `where` otherwise.
CReal parse_c_real(std::string_view name, std::string_view where);
std::string_view to_string(CReal r);

struct CSource {
  std::string header;  // P.h
  std::string source;  // P.c, includes "P.h"
};

// `prefix` must be a C identifier (c_identifier() makes one from a file
// stem). Throws InputError if the engine's centroid tables would exceed
// 2^18 values per output (an ECU table, not a workstation one).
CSource to_c(const Engine& engine, std::string_view prefix, CReal real);

// A file stem as a C identifier: other characters become '_', a leading
// digit gets a '_' before it.
std::string c_identifier(std::string_view stem);

}  // namespace swerve::fuzzy
