// swerve export: write a rulebase (FLL) in another format: FIS, FCL, FLL
// (normalised), or C99 for an ECU (a .c and its .h).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "fuzzy/io/exports.hpp"
#include "fuzzy/io/fll.hpp"
#include "generator/io/atomic_file.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

namespace {

struct ExportOptions {
  std::string rules;
  std::string output;
  std::string format;  // empty: from the output's extension
  std::string c_real = "double";
};

void run_export(const ExportOptions& o) {
  const std::filesystem::path out(o.output);
  std::string format = o.format;
  if (format.empty()) {
    format = out.extension().string();
    if (!format.empty()) format.erase(0, 1);
    if (!fuzzy::is_export_format(format)) {
      throw InputError(fmt::format("-o {}: cannot tell the format from the extension '{}' (give --format: {})",
                                   o.output, out.extension().string(), fuzzy::export_format_list()));
    }
  } else if (!fuzzy::is_export_format(format)) {
    throw InputError(
        fmt::format("--format: unknown format '{}' (expected one of {})", format, fuzzy::export_format_list()));
  }
  const fuzzy::CReal real = fuzzy::parse_c_real(o.c_real, "--c-real");
  const fuzzy::Engine engine = fuzzy::read_fll_file(o.rules);
  std::filesystem::path stem = out;
  stem.replace_extension();
  std::vector<fuzzy::ExportFile> files;
  try {
    files = fuzzy::export_engine(engine, format, stem.string(), real);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", o.output, e.what()));
  }

  // All files staged first, committed together: no half-written export.
  std::vector<std::unique_ptr<AtomicOutput>> staged;
  for (const fuzzy::ExportFile& f : files) {
    std::filesystem::path path = stem;
    path += f.extension;
    staged.push_back(std::make_unique<AtomicOutput>(path));
    std::ofstream file(staged.back()->temp(), std::ios::binary);
    file << f.text;
    file.close();
    if (!file) throw InputError(fmt::format("{}: cannot write", path.string()));
  }
  for (auto& s : staged) s->commit();
  for (auto& s : staged) fmt::print("wrote {}\n", s->final_path().string());
}

}  // namespace

void add_export(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a rulebase (FLL) as FIS (MATLAB, GNU Octave), FCL, FLL, or dependency-free C99 for an ECU "
      "(OUTPUT.c and OUTPUT.h: no heap, fixed tables, double or float)");
  cmd->add_option("rules", o->rules, "rulebase in FuzzyLite Language (.fll)")->required();
  cmd->add_option("-o,--output", o->output, "file to write; its extension names the format unless --format does")
      ->required();
  cmd->add_option("--format", o->format, "fll, fis, fcl or c");
  cmd->add_option("--c-real", o->c_real, "arithmetic of the c format: double or float")->capture_default_str();
  cmd->callback([o] { run_export(*o); });
}

}  // namespace swerve::cli
