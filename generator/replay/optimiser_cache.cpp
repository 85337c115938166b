#include "generator/replay/optimiser_cache.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <system_error>

#include "generator/io/atomic_file.hpp"
#include "generator/io/dataset.hpp"
#include "generator/sweep/digest.hpp"
#include "generator/util/error.hpp"
#include "generator/util/version.hpp"

namespace swerve {

namespace fs = std::filesystem;

namespace {

// Entries for the same key from two threads (a grid listing a case twice)
// would share AtomicOutput's temporary name; writes are rare and short.
std::mutex write_mutex;

// The stored genes if the entry is ours and still reproduces, else empty.
std::vector<double> cached_genes(const fs::path& file, const ResolvedCase& rc, const SolveSettings& s, DriverRun& run) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return {};
  try {
    const h5::File f = h5::File::open_read(file);
    const DatasetRoot root = read_dataset_root(f);
    if (root.settings_json != settings_json(s) || root.vehicle_json != vehicle_json(s.vehicle) || root.case_count != 1)
      return {};
    const h5::Table summary = h5::read_table(f.root(), "summary");
    const std::string outcome = summary.get<std::string>("outcome").at(0);
    const double clearance = summary.get<double>("min_clearance_m").at(0);
    std::vector<double> genes = h5::read_column<double>(f.root(), "cases/" + case_group_name(0) + "/genes");
    if (genes.size() != gene_count(rc.encoding)) return {};
    ReferenceRun ref = run_reference(rc.spec, s, decode(genes, rc.encoding), rc.horizon_s);
    const Assessment a = assess_run(ref.metrics, s);
    if (to_string(a.outcome) != outcome || !(ref.metrics.min_clearance_m == clearance ||
                                             (std::isinf(clearance) && std::isinf(ref.metrics.min_clearance_m))))
      return {};
    run.trajectory = std::move(ref.trajectory);
    run.metrics = ref.metrics;
    run.assessment = a;
    return genes;
  } catch (const InputError&) {
    return {};  // unreadable or another kind of file: solve again and replace it
  }
}

}  // namespace

std::string optimiser_cache_key(const CaseSpec& c, const SolveSettings& s) {
  const Obstacle& o = c.obstacle;
  return text_digest(fmt::format("swerve {} {} optimiser reference\ncase {:a} {} {:a} {:a} {:a} {:a} {:a} {:a}\n{}\n{}",
                                 swerve_version(), swerve_commit(), c.speed_mps, to_string(c.surface), o.gap_m,
                                 o.length_m, o.width_m, o.lateral_offset_m, o.speed_mps, o.decel_mps2, settings_json(s),
                                 vehicle_json(s.vehicle)));
}

OptimiserReference optimiser_reference(const ResolvedCase& rc, const SolveSettings& s, const fs::path& cache_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimiserReference ref;
  ref.horizon_s = rc.horizon_s;
  ref.seed = rc.seed;
  const fs::path entry = cache_dir.empty() ? fs::path() : cache_dir / (optimiser_cache_key(rc.spec, s) + ".h5");
  if (!entry.empty()) {
    ref.genes = cached_genes(entry, rc, s, ref.run);
    if (!ref.genes.empty()) {
      const h5::File f = h5::File::open_read(entry);
      ref.evaluations = h5::read_table(f.root(), "summary").get<std::uint64_t>("evaluations").at(0);
      ref.from_cache = true;
      ref.solve_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return ref;
    }
  }
  SolveSettings serial = s;
  serial.parallel = false;  // replay is parallel across scenarios
  SolveResult r = solve(rc, serial);
  ref.genes = r.best_genes;
  ref.evaluations = r.search.evaluations;
  ref.run.trajectory = r.trajectory;
  ref.run.metrics = r.metrics;
  ref.run.assessment = r.assessment;
  if (!entry.empty()) {
    std::lock_guard lock(write_mutex);
    std::error_code ec;
    fs::create_directories(cache_dir, ec);
    if (ec)
      throw InputError(fmt::format("--cache {}: cannot create the directory: {}", cache_dir.string(), ec.message()));
    AtomicOutput out(entry);
    {
      h5::File f = h5::File::create(out.temp());
      begin_dataset(f, s, "");
      append_cases(f, {{0, &r}});
      f.close();
    }
    out.commit();
  }
  ref.solve_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ref;
}

}  // namespace swerve
