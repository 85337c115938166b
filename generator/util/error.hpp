#pragma once
// One error type for everything a user can get wrong (files, flags, values).
// The CLI prints what() on one line and exits with code 2; no partial output
// may be left behind by the code that throws it.
#include <stdexcept>
#include <string>
#include <utility>

namespace swerve {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An InputError about one setting: "section.key: problem". A file reader
// catches it to name the line the key stands on (read_settings_sections).
struct SettingError : InputError {
  SettingError(std::string section_, std::string key_, std::string problem_)
      : InputError(section_ + "." + key_ + ": " + problem_),
        section(std::move(section_)),
        key(std::move(key_)),
        problem(std::move(problem_)) {}
  std::string section, key, problem;
};

}  // namespace swerve
