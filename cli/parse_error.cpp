#include <fmt/format.h>

#include <string>

#include "cli/commands.hpp"

namespace swerve::cli {

std::string parse_error_text(const CLI::App& app, int argc, char** argv, const CLI::ParseError& e) {
  std::string text = e.what();
  for (char& c : text)
    if (c == '\n') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (app.get_subcommands().empty() && (argc == 1 || argv[1][0] != '-')) {
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
    if (argc == 1) return fmt::format("no command given (commands: {})", names);
    return fmt::format("unknown command '{}' (commands: {})", argv[1], names);
  }
  return text;
}

std::string help_hint(const CLI::App& app) {
  const auto parsed = app.get_subcommands();
  return parsed.empty() ? std::string("swerve --help lists the commands")
                        : fmt::format("swerve {} --help lists the options", parsed.front()->get_name());
}

}  // namespace swerve::cli
