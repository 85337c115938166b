// swerve merge: the shards of a grid (swerve generate --shard K/N) joined into
// the dataset an unsharded run writes.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "cli/commands.hpp"
#include "generator/io/atomic_file.hpp"
#include "generator/sweep/digest.hpp"
#include "generator/sweep/merge.hpp"
#include "generator/util/error.hpp"

namespace swerve::cli {

namespace {

struct MergeCliOptions {
  std::string output;
  std::vector<std::string> inputs;
};

void run(const MergeCliOptions& o) {
  const std::filesystem::path out(o.output);
  if (out.extension() != ".h5") throw InputError(fmt::format("-o {}: the dataset must end in .h5", o.output));
  if (std::filesystem::is_directory(out)) throw InputError(fmt::format("-o {}: is a directory", o.output));
  check_writable_directory(out.parent_path());
  std::vector<std::filesystem::path> inputs(o.inputs.begin(), o.inputs.end());
  MergeOptions mo;
  mo.complete = true;
  const MergeResult r = merge_datasets(inputs, out, mo);
  fmt::print("merged    {} cases from {} file{} into {}\ndigest    {} (content without /timing)\n", r.cases, r.inputs,
             r.inputs == 1 ? "" : "s", o.output, content_digest(out));
}

}  // namespace

void add_merge(CLI::App& app) {
  auto o = std::make_shared<MergeCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Join the shards of a grid (generate --shard K/N) into the dataset an unsharded run writes");
  cmd->add_option("-o,--output", o->output, "dataset to write (.h5; replaced atomically)")->required();
  cmd->add_option("inputs", o->inputs,
                  "the shards' datasets: same grid, settings and build, every case of the selection exactly once")
      ->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace swerve::cli
