#include "generator/sweep/verify.hpp"

#include <hdf5.h>

#include <fmt/format.h>

#include <charconv>
#include <cstring>
#include <optional>
#include <set>

#include "generator/io/dataset.hpp"
#include "generator/io/h5.hpp"
#include "generator/io/h5_walk.hpp"

namespace swerve {

namespace {

constexpr std::string_view cases_prefix = "/cases/";

// The case index of a path inside /cases/NNNNNN, if it is one.
std::optional<std::size_t> case_of(std::string_view path) {
  if (!path.starts_with(cases_prefix)) return std::nullopt;
  path.remove_prefix(cases_prefix.size());
  const std::string_view name = path.substr(0, path.find_first_of("/@"));
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), index);
  if (ec != std::errc() || end != name.data() + name.size() || case_group_name(index) != name) return std::nullopt;
  return index;
}

std::string case_path(std::size_t index) { return fmt::format("{}{}", cases_prefix, case_group_name(index)); }

// The case index of `path` if it is a case group itself (not an object inside one).
std::optional<std::size_t> case_group_at(std::string_view path) {
  const auto c = case_of(path);
  return c && path == case_path(*c) ? c : std::nullopt;
}

// Compact values live in the checksummed object header; chunks need Fletcher-32.
bool has_checksum(hid_t dataset) {
  h5::Handle dcpl(H5Dget_create_plist(dataset), H5Pclose);
  if (dcpl.get() < 0) return false;
  if (H5Pget_layout(dcpl.get()) == H5D_COMPACT) return true;
  unsigned flags = 0;
  std::size_t n = 0;
  unsigned config = 0;
  return H5Pget_filter_by_id2(dcpl.get(), H5Z_FILTER_FLETCHER32, &flags, &n, nullptr, 0, nullptr, &config) >= 0;
}

class VerifyVisitor : public h5::Visitor {
 public:
  explicit VerifyVisitor(VerifyReport& r) : r_(r) {}

  void object(const std::string& path) override {
    ++r_.objects;
    if (const auto c = case_group_at(path)) case_groups.insert(*c);
  }
  void attribute(const std::string& path, const std::string& name, const h5::Values& v) override {
    count(v);
    // A case group's name and its case_index attribute must agree.
    const auto c = case_group_at(path);
    if (name == case_digest_attribute && c && v.is_strings && v.strings.size() == 1)
      digests[*c] = std::string(v.strings.front());
    if (name == "case_index" && c) {
      std::uint64_t stored = 0;
      if (v.is_strings || v.bytes.size() != sizeof stored || H5Tget_class(v.type) != H5T_INTEGER) {
        damage(path + "@case_index", "not one integer");
        return;
      }
      std::memcpy(&stored, v.bytes.data(), sizeof stored);
      if (stored != *c) damage(path + "@case_index", fmt::format("is {}, the group's name says {}", stored, *c));
    }
  }
  void dataset(const std::string&, const h5::Values& v) override {
    count(v);
    if (!v.bytes.empty() && !has_checksum(v.object)) ++r_.unprotected;
  }
  void unreadable(const std::string& path, const std::string& reason) override { damage(path, reason); }

  void damage(const std::string& path, std::string reason) {
    if (const auto c = case_of(path))
      r_.cases[*c].push_back({path, std::move(reason)});
    else
      r_.other.push_back({path, std::move(reason)});
  }

  std::set<std::size_t> case_groups;
  std::map<std::size_t, std::string> digests;  // the stored content_digest of each case group

 private:
  void count(const h5::Values& v) {
    ++r_.values;
    r_.bytes += v.is_strings ? 0 : v.bytes.size();
    for (std::string_view s : v.strings) r_.bytes += s.size();
  }
  VerifyReport& r_;
};

}  // namespace

std::vector<std::size_t> VerifyReport::damaged_cases() const {
  std::vector<std::size_t> out;
  for (const auto& [index, list] : cases) out.push_back(index);
  return out;
}

VerifyReport verify_dataset(const std::filesystem::path& file) {
  VerifyReport r;
  r.file = file;
  const h5::File f = h5::File::open_read(file);
  VerifyVisitor v(r);
  h5::walk(f, v);
  // Each case group's digest covers what the checksums do not: values kept
  // outside checksummed storage (variable-length strings), chunk indexes, names.
  const h5::Group cases_group = f.root().exists("cases") ? f.root().open_group("cases") : h5::Group();
  for (std::size_t c : v.case_groups) {
    if (r.cases.contains(c)) continue;  // already damaged
    const auto stored = v.digests.find(c);
    if (stored == v.digests.end()) {
      ++r.cases_without_digest;
      continue;
    }
    const std::string path = case_path(c);
    try {
      const h5::Group g = cases_group.open_group(case_group_name(c));
      if (const std::string now = case_digest(g.id()); now != stored->second)
        v.damage(path, fmt::format("content digest {} differs from the stored {}", now, stored->second));
    } catch (const InputError& e) {
      v.damage(path, e.what());
    }
  }
  // /summary's rows and the case groups must name the same cases.
  try {
    const h5::Table summary = h5::read_table(f.root(), "summary");
    const auto& listed = summary_column<std::uint64_t>(summary, "case_index", file);
    const std::set<std::size_t> rows(listed.begin(), listed.end());
    for (std::size_t c : rows)
      if (!v.case_groups.contains(c) && !r.cases.contains(c))
        v.damage(case_path(c), "listed in /summary but not found");
    for (std::size_t c : v.case_groups)
      if (!rows.contains(c)) v.damage(case_path(c), "not listed in /summary");
  } catch (const InputError& e) {
    if (r.other.empty()) v.damage("/summary", e.what());  // already reported by the walk otherwise
  }
  return r;
}

std::string damage_summary(const VerifyReport& r) {
  std::size_t count = r.other.size();
  for (const auto& [index, list] : r.cases) count += list.size();
  if (count == 0) return "not damaged";
  const bool in_case = !r.cases.empty();
  const Damage& first = in_case ? r.cases.begin()->second.front() : r.other.front();
  std::string out = in_case
                        ? fmt::format("case {} is damaged ({}: {})", r.cases.begin()->first, first.path, first.reason)
                        : fmt::format("{} is damaged ({})", first.path, first.reason);
  if (count > 1) out += fmt::format(", and {} more object{}", count - 1, count == 2 ? "" : "s");
  return out;
}

std::string verify_text(const VerifyReport& r) {
  std::string out = fmt::format("{}: read {} objects, {} datasets and attributes, {} bytes of values", r.file.string(),
                                r.objects, r.values, r.bytes);
  if (r.cases_without_digest > 0)
    out += fmt::format("; {} case{} without a content digest (written before digests were added)",
                       r.cases_without_digest, r.cases_without_digest == 1 ? "" : "s");
  if (r.unprotected > 0)
    out += fmt::format(
        "; {} dataset{} without a checksum (written before checksums were added: their damage can "
        "go unseen)",
        r.unprotected, r.unprotected == 1 ? "" : "s");
  if (r.ok()) return out + ": OK\n";
  out += fmt::format(": {} damaged case{}, {} damaged object{} outside /cases\n", r.cases.size(),
                     r.cases.size() == 1 ? "" : "s", r.other.size(), r.other.size() == 1 ? "" : "s");
  for (const auto& [index, list] : r.cases)
    for (const Damage& d : list) out += fmt::format("damaged case {}: {}: {}\n", index, d.path, d.reason);
  for (const Damage& d : r.other) out += fmt::format("damaged: {}: {}\n", d.path, d.reason);
  return out;
}

}  // namespace swerve
