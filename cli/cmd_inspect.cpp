// swerve inspect: what a dataset holds, and whether it follows the schema.
#include <fmt/format.h>

#include <memory>

#include "cli/commands.hpp"
#include "generator/sweep/dataset_schema.hpp"
#include "generator/sweep/inspect.hpp"
#include "generator/sweep/verify.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

namespace {

struct InspectOptions {
  std::string file;
  bool json = false, print_schema = false, verify = false;
};

void run(const InspectOptions& o) {
  if (o.print_schema) {
    fmt::print("{}\n", dataset_schema_json().dump(2));
    return;
  }
  if (o.file.empty()) throw InputError("inspect: give a dataset file (or --print-schema)");
  if (o.verify) {
    const VerifyReport r = verify_dataset(o.file);
    fmt::print("{}", verify_text(r));
    if (!r.ok())
      throw InputError(fmt::format("{}: damaged ({} case{} and {} other object{}, listed above)", o.file,
                                   r.cases.size(), r.cases.size() == 1 ? "" : "s", r.other.size(),
                                   r.other.size() == 1 ? "" : "s"));
    return;
  }
  const DatasetOverview ov = inspect_dataset(o.file);
  if (o.json)
    fmt::print("{}\n", overview_json(ov).dump(2));
  else
    fmt::print("{}", overview_text(ov));
  if (!ov.schema.ok())
    throw InputError(fmt::format("{}: does not follow the dataset schema ({} problem{}, listed above)", o.file,
                                 ov.schema.problem_count, ov.schema.problem_count == 1 ? "" : "s"));
}

}  // namespace

void add_inspect(CLI::App& app) {
  auto o = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand("inspect", "Summarise a dataset and check it against the schema");
  cmd->add_option("file", o->file, "dataset (.h5) written by swerve generate or solve");
  cmd->add_flag("--json", o->json, "print the report as one JSON object");
  cmd->add_flag("--verify", o->verify,
                "read every value back, checking HDF5's checksums and each case's content digest, and list damaged "
                "cases by index (exit 2 when any)");
  cmd->add_flag("--print-schema", o->print_schema,
                "print the machine-readable layout (schema/dataset.schema.json) and exit");
  cmd->callback([o] { run(*o); });
}

}  // namespace swerve::cli
