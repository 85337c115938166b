#include "cli/settings_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <concepts>
#include <cstdint>
#include <string>

#include "generator/manoeuvre/settings_table.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

namespace {

class OptionAdder {
 public:
  explicit OptionAdder(CLI::App& cmd) : cmd_(cmd) {}

  void operator()(const SettingInfo& i, double& f) {
    if (i.flag.empty()) return;
    cmd_.add_option_function<double>(
        std::string(i.flag), [&f, i](double v) { f = checked(i, v) * i.scale; },
        help(i, fmt::format("{:g}", f / i.scale)));
  }
  void operator()(const SettingInfo& i, std::optional<double>& f) {
    if (i.flag.empty()) return;
    cmd_.add_option_function<double>(
        std::string(i.flag), [&f, i](double v) { f = checked(i, v) * i.scale; },
        help(i, f ? fmt::format("{:g}", *f / i.scale) : std::string(i.absent)));
  }
  void operator()(const SettingInfo& i, bool& f) {
    if (i.flag.empty()) return;
    const bool negated = i.flag.starts_with('!');
    cmd_.add_flag(std::string(i.flag), f,
                  fmt::format("[{}] {} = {} ({}; default {})", i.section, i.key, negated ? "false" : "true", i.doc, f));
  }
  template <std::integral I>
  void operator()(const SettingInfo& i, I& f) {
    if (i.flag.empty()) return;
    cmd_.add_option_function<std::int64_t>(
        std::string(i.flag), [&f, i](std::int64_t v) { f = static_cast<I>(checked(i, static_cast<double>(v))); },
        help(i, fmt::format("{}", f)));
  }
  template <class E>
  void operator()(const SettingInfo& i, Choice<E> c) {
    if (i.flag.empty()) return;
    cmd_.add_option_function<std::string>(
        std::string(i.flag), [c, i](const std::string& v) { c.value = c.parse(v, i.flag); },
        help(i, std::string(to_string(c.value))));
  }
  void operator()(const SettingInfo&, Penalties) {}  // files only

 private:
  static double checked(const SettingInfo& i, double v) {
    if (const auto problem = i.check.problem(v)) throw InputError(fmt::format("{}: {}", i.flag, *problem));
    return v;
  }
  static std::string help(const SettingInfo& i, const std::string& default_text) {
    std::string h(i.doc);
    if (!i.unit.empty()) h += fmt::format(" [{}]", i.unit);
    return h + fmt::format(" (default {}; [{}] {})", default_text, i.section, i.key);
  }
  CLI::App& cmd_;
};

}  // namespace

void add_settings_options(CLI::App& cmd, SolveSettings& s) { visit_solve_settings(s, OptionAdder(cmd)); }

}  // namespace swerve::cli
