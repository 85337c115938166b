// bench_verify: how many single-byte corruptions of a dataset's case data
// `swerve inspect --verify` catches.
//
//   build/bench/bench_verify FILE [--flips 100] [--seed 1]
//
// (BENCH_VERIFY_KEEP=1 keeps the copy of each missed flip, named by its offset.)
//
// FILE must verify clean. Each trial copies it, XORs one byte with a random
// non-zero mask at an offset drawn uniformly over the span of the file that
// holds /cases (from the first case object's header to the end of the last
// case dataset's values), and verifies the copy. A flip is "in data" when it
// lands in a case dataset's stored values (a chunk, or a compact dataset's
// values inside its header), otherwise "in metadata or free space" (the rest
// of the object headers, chunk indexes, link heaps, padding). An uncaught flip is "harmless"
// when the copy's content digest (every value read back) equals FILE's: it hit
// bytes nothing reads. Otherwise it is "missed": damage that went unseen.
#include <hdf5.h>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "generator/io/h5.hpp"
#include "generator/io/h5_walk.hpp"
#include "generator/sweep/digest.hpp"
#include "generator/sweep/verify.hpp"
#include "generator/util/error.hpp"
#include "generator/util/random.hpp"

using namespace swerve;
namespace fs = std::filesystem;

namespace {

struct Range {
  haddr_t begin, end;
};

// Where the values of every dataset under /cases are stored (its chunks, or
// for a compact dataset the run of its value bytes inside its object header),
// and the header addresses of its objects.
class CaseLayout : public h5::Visitor {
 public:
  CaseLayout(const h5::File& f, const std::string& bytes) : f_(f), bytes_(bytes) {}
  void object(const std::string& path) override {
    if (!path.starts_with("/cases/")) return;
    H5O_info_t info;
    if (H5Oget_info_by_name2(f_.root().id(), path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) >= 0)
      headers.push_back(header_ = info.addr);
  }
  void dataset(const std::string& path, const h5::Values& v) override {
    if (!path.starts_with("/cases/") || v.bytes.empty()) return;
    const h5::Handle dcpl(H5Dget_create_plist(v.object), H5Pclose);
    if (H5Pget_layout(dcpl.get()) == H5D_COMPACT) {
      const std::string_view values(reinterpret_cast<const char*>(v.bytes.data()), v.bytes.size());
      const std::size_t at = bytes_.find(values, header_);
      if (at == std::string::npos) throw InputError(path + ": compact values not found after its header");
      values_.push_back({at, at + values.size()});
      return;
    }
    const h5::Handle space(H5Dget_space(v.object), H5Sclose);
    hsize_t n = 0;
    if (H5Dget_num_chunks(v.object, space.get(), &n) < 0) return;
    for (hsize_t i = 0; i < n; ++i) {
      hsize_t offset[8] = {};
      unsigned mask = 0;
      haddr_t addr = 0;
      hsize_t size = 0;
      if (H5Dget_chunk_info(v.object, space.get(), i, offset, &mask, &addr, &size) >= 0)
        values_.push_back({addr, addr + size});
    }
  }
  void unreadable(const std::string& path, const std::string& reason) override {
    throw InputError(fmt::format("{}: {}", path, reason));
  }
  std::vector<Range> values_;
  std::vector<haddr_t> headers;

 private:
  const h5::File& f_;
  const std::string& bytes_;
  haddr_t header_ = 0;
};

bool caught(const fs::path& file) {
  try {
    return !verify_dataset(file).ok();
  } catch (const InputError&) {
    return true;  // not even openable: caught
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string file;
  std::size_t flips = 100;
  std::uint64_t seed = 1;
  CLI::App app{"bench_verify: flips single bytes of a clean dataset and counts what verify_dataset catches"};
  app.add_option("file", file, "a dataset that verifies clean")->required();
  app.add_option("--flips", flips, "bytes to flip, one at a time")->capture_default_str();
  app.add_option("--seed", seed, "which bytes")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (!verify_dataset(file).ok()) throw std::invalid_argument(file + " does not verify clean");
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_verify: {}\n", e.what());
    return 2;
  }
  const std::string digest = content_digest(file);
  std::vector<Range> values;
  haddr_t lo = 0, hi = 0;
  {
    const h5::File f = h5::File::open_read(file);
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CaseLayout layout(f, bytes);
    h5::walk(f, layout);
    values = layout.values_;
    std::sort(values.begin(), values.end(), [](const Range& a, const Range& b) { return a.begin < b.begin; });
    lo = *std::min_element(layout.headers.begin(), layout.headers.end());
    hi = values.back().end;
    for (const Range& r : values) lo = std::min(lo, r.begin);
  }
  std::uint64_t data_bytes = 0;
  for (const Range& r : values) data_bytes += r.end - r.begin;
  fmt::print("{}: /cases spans bytes {}..{} ({} bytes, {:.1f}% of them the values of {} case datasets)\n", file, lo, hi,
             hi - lo, 100.0 * static_cast<double>(data_bytes) / static_cast<double>(hi - lo), values.size());

  const fs::path copy = fs::temp_directory_path() / fmt::format("bench_verify_{}.h5", ::getpid());
  Rng rng(seed);
  std::size_t in_data = 0, data_caught = 0, in_meta = 0, meta_caught = 0, meta_harmless = 0, meta_missed = 0,
              data_missed = 0;
  for (std::size_t k = 0; k < flips; ++k) {
    const haddr_t at = lo + rng.below(hi - lo);
    const auto mask = static_cast<char>(1 + rng.below(255));
    fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
    {
      std::fstream s(copy, std::ios::in | std::ios::out | std::ios::binary);
      s.seekg(static_cast<std::streamoff>(at));
      char c = 0;
      s.get(c);
      s.seekp(static_cast<std::streamoff>(at));
      s.put(static_cast<char>(c ^ mask));
    }
    const bool data =
        std::any_of(values.begin(), values.end(), [&](const Range& r) { return at >= r.begin && at < r.end; });
    const bool hit = caught(copy);
    bool harmless = false;
    if (!hit) {
      try {
        harmless = content_digest(copy) == digest;
      } catch (const InputError&) {
      }
    }
    if (data) {
      ++in_data;
      data_caught += hit;
      data_missed += !hit && !harmless;
    } else {
      ++in_meta;
      meta_caught += hit;
      meta_harmless += !hit && harmless;
      meta_missed += !hit && !harmless;
      if (!hit && !harmless && std::getenv("BENCH_VERIFY_KEEP"))
        fs::copy_file(copy, fmt::format("{}.missed-{}.h5", copy.string(), at), fs::copy_options::overwrite_existing);
    }
  }
  fs::remove(copy);
  fmt::print("flips: {} (seed {})\n", flips, seed);
  fmt::print("  in case data (stored values):     {:3}, caught {:3}, missed {}\n", in_data, data_caught, data_missed);
  fmt::print("  in metadata or free space:        {:3}, caught {:3}, harmless {:3} (content unchanged), missed {}\n",
             in_meta, meta_caught, meta_harmless, meta_missed);
  fmt::print("caught {} of the {} flips that changed what the file holds\n", data_caught + meta_caught,
             in_data + in_meta - meta_harmless);
  return data_missed + meta_missed == 0 ? 0 : 1;
}
