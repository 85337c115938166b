#pragma once
// The command-line options of the settings table's rows that have one
// (generator/manoeuvre/settings_table.hpp): each writes its field of `s` when
// given, checked against the row's range and named by its option in errors.
#include <fmt/format.h>

#include <functional>
#include <map>
#include <string>

#include "cli/commands.hpp"
#include "generator/manoeuvre/solve.hpp"
#include "generator/util/setting.hpp"

namespace swerve::cli {

// `s` must outlive the parse (the options write into it); its values at the
// call are the defaults the help shows.
void add_settings_options(CLI::App& cmd, SolveSettings& s);

}  // namespace swerve::cli

namespace swerve::cli {

// The options of a table's rows for settings read only after the command line
// (a grid's [sensing]): what the command line gives goes on top of them.
//   LateOptions<SensingSettings> o(cmd, visit_sensing);  ...  o.apply(grid.sensing);
template <class Settings>
class LateOptions {
 public:
  using Visit = void (*)(Settings&, const std::function<void(const SettingInfo&, double*, bool*)>&);
  LateOptions(CLI::App& cmd, Visit visit) : visit_(visit) {
    Settings defaults;
    visit_(defaults, [&](const SettingInfo& i, double* number, bool* flag) {
      if (i.flag.empty()) return;
      Given& g = given_[std::string(i.flag)];
      std::string help(i.doc);
      if (!i.unit.empty()) help += fmt::format(" [{}]", i.unit);
      if (number)
        g.option = cmd.add_option(std::string(i.flag), g.number,
                                  fmt::format("{} (default {:g}; [{}] {})", help, *number / i.scale, i.section, i.key));
      else
        g.option =
            cmd.add_flag(std::string(i.flag), g.flag, fmt::format("[{}] {} = true ({})", i.section, i.key, help));
    });
  }
  // Every option given, checked against its row's range, into `s`.
  void apply(Settings& s) const {
    visit_(s, [&](const SettingInfo& i, double* number, bool* flag) {
      const auto it = given_.find(std::string(i.flag));
      if (i.flag.empty() || it == given_.end() || it->second.option->count() == 0) return;
      if (number) {
        if (const auto problem = i.check.problem(it->second.number))
          throw InputError(fmt::format("{}: {}", i.flag, *problem));
        *number = it->second.number * i.scale;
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
