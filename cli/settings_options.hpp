#pragma once
// Command-line options made from the settings tables' rows that have one
// (generator/util/setting.hpp), each checked against its row's range and named
// by its option in errors. Header-only, so that the benches take the same options.
//   add_settings_options(cmd, s)   the solve table: each option writes its field of `s`
//   LateOptions                    a table whose settings are read after the command
//                                  line (a grid's [sensing]): the options go on top
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <concepts>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "cli/commands.hpp"
#include "generator/manoeuvre/settings_table.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/error.hpp"
#include "generator/util/setting.hpp"

namespace swerve::cli {

namespace settings_options_detail {

// `v` as given for the row's option, or InputError "--option: must be ...".
inline double checked(const SettingInfo& i, double v) {
  if (const auto problem = i.check.problem(v)) throw InputError(fmt::format("{}: {}", i.flag, *problem));
  return v;
}
inline std::string option_help(const SettingInfo& i, const std::string& default_text) {
  return fmt::format("{} (default {}; [{}] {})", described(i), default_text, i.section, i.key);
}
inline std::string flag_help(const SettingInfo& i, bool default_value) {
  const bool negated = i.flag.starts_with('!');
  return fmt::format("[{}] {} = {} ({}; default {})", i.section, i.key, negated ? "false" : "true", i.doc,
                     default_value);
}

class OptionAdder {
 public:
  explicit OptionAdder(CLI::App& cmd) : cmd_(cmd) {}

  void operator()(const SettingInfo& i, double& f) {
    if (i.flag.empty()) return;
    cmd_.add_option_function<double>(
        std::string(i.flag), [&f, i](double v) { f = checked(i, v) * i.scale; },
        option_help(i, fmt::format("{:g}", f / i.scale)));
  }
  void operator()(const SettingInfo& i, std::optional<double>& f) {
    if (i.flag.empty()) return;
    cmd_.add_option_function<double>(
        std::string(i.flag), [&f, i](double v) { f = checked(i, v) * i.scale; },
        option_help(i, f ? fmt::format("{:g}", *f / i.scale) : std::string(i.absent)));
  }
  void operator()(const SettingInfo& i, bool& f) {
    if (i.flag.empty()) return;
    cmd_.add_flag(std::string(i.flag), f, flag_help(i, f));
  }
  template <std::integral I>
  void operator()(const SettingInfo& i, I& f) {
    if (i.flag.empty()) return;
    cmd_.add_option_function<std::int64_t>(
        std::string(i.flag), [&f, i](std::int64_t v) { f = static_cast<I>(checked(i, static_cast<double>(v))); },
        option_help(i, fmt::format("{}", f)));
  }
  template <class E>
  void operator()(const SettingInfo& i, Choice<E> c) {
    if (i.flag.empty()) return;
    cmd_.add_option_function<std::string>(
        std::string(i.flag), [c, i](const std::string& v) { c.value = c.parse(v, i.flag); },
        option_help(i, std::string(to_string(c.value))));
  }
  void operator()(const SettingInfo&, Penalties) {}  // files only

 private:
  CLI::App& cmd_;
};

}  // namespace settings_options_detail

// `s` must outlive the parse (the options write into it); its values at the
// call are the defaults the help shows.
inline void add_settings_options(CLI::App& cmd, SolveSettings& s) {
  visit_solve_settings(s, settings_options_detail::OptionAdder(cmd));
}

// The options of a table's rows for settings read only after the command line
// (a grid's [sensing]): what the command line gives goes on top of them.
// `visit` walks the table's fields as numbers or flags (cmd_replay's sensing_fields).
//   LateOptions<SensingSettings> o(cmd, sensing_fields);  ...  o.apply(grid.sensing);
template <class Settings>
class LateOptions {
 public:
  using Visit = void (*)(Settings&, const std::function<void(const SettingInfo&, double*, bool*)>&);
  LateOptions(CLI::App& cmd, Visit visit) : visit_(visit) {
    Settings defaults;
    visit_(defaults, [&](const SettingInfo& i, double* number, bool* flag) {
      if (i.flag.empty()) return;
      Given& g = given_[std::string(i.flag)];
      using namespace settings_options_detail;
      if (number)
        g.option =
            cmd.add_option(std::string(i.flag), g.number, option_help(i, fmt::format("{:g}", *number / i.scale)));
      else
        g.option = cmd.add_flag(std::string(i.flag), g.flag, flag_help(i, *flag));
    });
  }
  // Every option given, checked against its row's range, into `s`.
  void apply(Settings& s) const {
    visit_(s, [&](const SettingInfo& i, double* number, bool* flag) {
      const auto it = given_.find(std::string(i.flag));
      if (i.flag.empty() || it == given_.end() || it->second.option->count() == 0) return;
      if (number) {
        *number = settings_options_detail::checked(i, it->second.number) * i.scale;
      } else {
        *flag = it->second.flag;
      }
    });
  }

 private:
  struct Given {
    CLI::Option* option = nullptr;
    double number = 0.0;
    bool flag = false;
  };
  Visit visit_;
  std::map<std::string, Given, std::less<>> given_;
};

}  // namespace swerve::cli
