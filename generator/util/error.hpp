#pragma once
// One error type for everything a user can get wrong (files, flags, values).
// The CLI prints what() on one line and exits with code 2; no partial output
// may be left behind by the code that throws it.
#include <stdexcept>
#include <string>

namespace swerve {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace swerve
