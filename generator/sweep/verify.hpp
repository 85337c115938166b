#pragma once
// `swerve inspect --verify`: every byte a swerve dataset holds read back and
// checked. HDF5 checks each object header's checksum (which covers the values
// of compact datasets) and each chunk's Fletcher-32 checksum (which every
// larger dataset swerve writes has) as it reads them (h5.hpp, Storage). Each
// case group's content_digest is recomputed: it covers what those checksums do
// not (variable-length strings in the global heap, chunk indexes, link names).
// And the case groups' names, their case_index attributes and /summary's
// case_index column must agree.
//
// Damage is reported per object and gathered by case: a damaged case can be
// recomputed (`generate --resume` after removing it, or a new run of the case);
// damage outside /cases (the summary, the root's settings) spoils the file.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace swerve {

struct Damage {
  std::string path;    // object, or "path@attribute"
  std::string reason;  // HDF5's, or the disagreement found
};

struct VerifyReport {
  std::filesystem::path file;
  std::size_t objects = 0;               // groups and datasets read
  std::size_t values = 0;                // datasets and attributes read
  std::size_t bytes = 0;                 // their values' bytes
  std::size_t unprotected = 0;           // non-empty datasets neither compact nor with Fletcher-32 (older files)
  std::size_t cases_without_digest = 0;  // case groups without a content_digest (older files)
  std::map<std::size_t, std::vector<Damage>> cases;  // damage inside /cases/NNNNNN, by case index
  std::vector<Damage> other;                         // damage anywhere else
  bool ok() const { return cases.empty() && other.empty(); }
  std::vector<std::size_t> damaged_cases() const;
};

// Throws InputError when the file cannot be opened as HDF5 at all.
VerifyReport verify_dataset(const std::filesystem::path& file);

// One line for an error message: the first damaged object and how many more,
// e.g. "case 3 is damaged (/cases/000003/trajectory/vx_mps: ... checksum), and 1 more object".
std::string damage_summary(const VerifyReport& r);

// "run.h5: read 612 objects, ...: OK", or that line and the damage, one line per object.
std::string verify_text(const VerifyReport& r);

}  // namespace swerve
