#pragma once
// A row of a settings table: one setting of a settings file, written once with
// its TOML section and key, where the files swerve writes store it, its range,
// unit and meaning, and its command-line option if it has one. A table is a
// function visit_...(settings, visitor) that calls visitor(info, field) for
// each row (generator/manoeuvre/settings_table.hpp,
// generator/vehicle/vehicle_table.hpp); the readers and writers that walk the
// tables are in generator/io/settings_io.hpp.
//
// A field is a double, an integer, a bool, an optional double (absent: the
// row's `absent` says what then), a choice (Choice<E>: an enum and its names),
// or three numbers (Penalties).
#include <fmt/format.h>

#include <array>
#include <concepts>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "generator/util/error.hpp"
#include "generator/util/number_check.hpp"
#include "generator/util/units.hpp"

namespace swerve {

struct SettingInfo {
  std::string_view section;  // TOML section, dotted for a sub-table ("tyres.dry")
  std::string_view key;      // TOML key
  std::string_view group;    // the stored JSON's object holding it, dotted ("": the top level)
  std::string_view stored;   // its key there
  std::string_view unit;     // "" for none
  std::string_view doc;
  NumberCheck check = {};
  std::string_view flag = {};    // a command-line option ("!--no-x": a flag that sets false), if any
  double scale = 1.0;            // the TOML value times this is the field's (degrees to radians)
  std::string_view absent = {};  // optional fields: what absence means (the stored JSON says so too)
};

// The rows of one TOML section that a file stores in `group` under their own
// key: row(key, unit, doc, check, field[, flag]) is visitor(SettingInfo{section,
// key, group, key, unit, doc, check, flag}, field).
template <class V>
auto rows_of(V& visitor, std::string_view section, std::string_view group) {
  return [&visitor, section, group](std::string_view key, std::string_view unit, std::string_view doc,
                                    NumberCheck check, auto&& field, std::string_view flag = {}) {
    visitor(SettingInfo{section, key, group, key, unit, doc, check, flag}, field);
  };
}

// A row read in degrees (unit "deg" or "deg/s") and stored in radians in its
// section's group under `stored`.
inline SettingInfo in_degrees(std::string_view section, std::string_view key, std::string_view stored,
                              std::string_view unit, std::string_view doc, NumberCheck check) {
  return SettingInfo{section, key, section, stored, unit, doc, check, {}, rad_per_deg};
}

// "road-wheel steer limit [deg]": the row's meaning with its unit, as help and comments show it.
inline std::string described(const SettingInfo& i) {
  return i.unit.empty() ? std::string(i.doc) : fmt::format("{} [{}]", i.doc, i.unit);
}

template <class E>
struct Choice {
  E& value;
  std::vector<std::string_view> (*names)();
  E (*parse)(std::string_view name, std::string_view where);
};

// The thesis's penalties of flags 1, 2 and 3 (a TOML list of three).
struct Penalties {
  std::array<double, 3>& value;
};

// Every number of a table within its row's range; InputError "section.key: ...".
struct RangeCheck {
  static void check(const SettingInfo& i, double v) {
    if (const auto problem = i.check.problem(v / i.scale))
      throw SettingError(std::string(i.section), std::string(i.key), *problem);
  }
  void operator()(const SettingInfo& i, const double& f) const { check(i, f); }
  void operator()(const SettingInfo& i, const std::optional<double>& f) const {
    if (f) check(i, *f);
  }
  void operator()(const SettingInfo& i, Penalties p) const {
    for (double v : p.value) check(i, v);
  }
  void operator()(const SettingInfo&, const bool&) const {}
  template <std::integral I>
  void operator()(const SettingInfo& i, const I& f) const {
    check(i, static_cast<double>(f));
  }
  template <class E>
  void operator()(const SettingInfo&, Choice<E>) const {}
};

}  // namespace swerve
