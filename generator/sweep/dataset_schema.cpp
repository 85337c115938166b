#include "generator/sweep/dataset_schema.hpp"

#include <hdf5.h>

#include <fmt/format.h>

#include <map>
#include <optional>

#include "generator/io/dataset.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace {

using json = nlohmann::ordered_json;

json items_json(const std::vector<LayoutItem>& items, bool with_unit) {
  json a = json::array();
  for (const LayoutItem& i : items) {
    json o{{"name", i.name}, {"type", i.type}};
    if (with_unit || !i.unit.empty()) o["unit"] = i.unit;
    o["description"] = i.description;
    a.push_back(o);
  }
  return a;
}

// The datasets of a case group whose lengths must agree (one output grid; one entry per generation).
std::vector<std::vector<std::string>> same_length_sets() {
  std::vector<std::string> samples, history;
  for (const LayoutItem& d : case_dataset_layout()) {
    if (d.name.starts_with("inputs/") || d.name.starts_with("trajectory/")) samples.push_back(d.name);
    if (d.name.starts_with("history/")) history.push_back(d.name);
  }
  return {samples, history};
}

struct Closer {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Closer() {
    if (id >= 0) close(id);
  }
};

// The layout's name for a stored type: f64 i64 u64 i32 u8 str (fixed), vstr, or "other".
std::string dtype_name(hid_t t) {
  const H5T_class_t c = H5Tget_class(t);
  const std::size_t size = H5Tget_size(t);
  if (c == H5T_FLOAT) return size == 8 ? "f64" : "other";
  if (c == H5T_INTEGER) {
    const bool sign = H5Tget_sign(t) != H5T_SGN_NONE;
    if (size == 8) return sign ? "i64" : "u64";
    if (size == 4 && sign) return "i32";
    if (size == 1 && !sign) return "u8";
    return "other";
  }
  if (c == H5T_STRING) return H5Tis_variable_str(t) > 0 ? "vstr" : "str";
  return "other";
}

bool attr_type_matches(hid_t t, const std::string& want) {
  const std::string d = dtype_name(t);
  if (want == "string") return d == "str" || d == "vstr";
  if (want == "int64") return d == "i64";
  if (want == "uint64") return d == "u64";
  if (want == "float64") return d == "f64";
  return false;
}

class Checker {
 public:
  Checker(const h5::File& f, std::size_t max_reported) : f_(f), max_(max_reported) {}

  void problem(std::string text) {
    ++report_.problem_count;
    if (report_.problems.size() < max_) report_.problems.push_back(std::move(text));
  }

  // Attribute `name` of the object at `path` with the layout's type.
  void attribute(hid_t obj, const std::string& path, const LayoutItem& a) {
    if (H5Aexists(obj, a.name.c_str()) <= 0) return problem(fmt::format("{}: attribute '{}' is missing", path, a.name));
    Closer attr{H5Aopen(obj, a.name.c_str(), H5P_DEFAULT), H5Aclose};
    Closer type{H5Aget_type(attr.id), H5Tclose};
    if (!attr_type_matches(type.id, a.type))
      problem(fmt::format("{}: attribute '{}' is {}, expected {}", path, a.name, dtype_name(type.id), a.type));
  }

  void table(const std::string& name, const std::vector<LayoutItem>& fields) {
    if (!f_.root().exists(name)) return problem(fmt::format("/{} is missing", name));
    h5::Table t;
    try {
      t = h5::read_table(f_.root(), name);
    } catch (const InputError& e) {
      return problem(fmt::format("/{}: {}", name, e.what()));
    }
    if (t.fields.size() != fields.size())
      problem(fmt::format("/{} has {} fields, the layout {}", name, t.fields.size(), fields.size()));
    for (std::size_t k = 0; k < std::min(t.fields.size(), fields.size()); ++k) {
      const h5::Field& got = t.fields[k];
      const LayoutItem& want = fields[k];
      const char* types[] = {"f64", "i64", "u64", "i32", "u8", "str"};
      if (got.name != want.name || types[static_cast<int>(got.type)] != want.type || got.unit != want.unit)
        problem(fmt::format("/{} field {} is '{}' ({}, unit '{}'), expected '{}' ({}, unit '{}')", name, k, got.name,
                            types[static_cast<int>(got.type)], got.unit, want.name, want.type, want.unit));
    }
    tables_[name] = std::move(t);
  }

  std::optional<std::size_t> length(hid_t group, const std::string& gpath, const LayoutItem& d) {
    const std::string path = gpath + "/" + d.name;
    if (H5Lexists(group, d.name.substr(0, d.name.find('/')).c_str(), H5P_DEFAULT) <= 0 ||
        H5Lexists(group, d.name.c_str(), H5P_DEFAULT) <= 0) {
      problem(fmt::format("{} is missing", path));
      return std::nullopt;
    }
    Closer ds{H5Dopen2(group, d.name.c_str(), H5P_DEFAULT), H5Dclose};
    if (ds.id < 0) {
      problem(fmt::format("{} is not a dataset", path));
      return std::nullopt;
    }
    Closer type{H5Dget_type(ds.id), H5Tclose};
    Closer space{H5Dget_space(ds.id), H5Sclose};
    if (dtype_name(type.id) != d.type) problem(fmt::format("{} is {}, expected {}", path, dtype_name(type.id), d.type));
    if (H5Sget_simple_extent_ndims(space.id) != 1) {
      problem(fmt::format("{} is not one-dimensional", path));
      return std::nullopt;
    }
    for (const char* a : {"unit", "description"})
      if (H5Aexists(ds.id, a) <= 0) problem(fmt::format("{} has no '{}' attribute", path, a));
    if (H5Aexists(ds.id, "unit") > 0) {
      const std::string unit =
          h5::Dataset(h5::Handle(H5Dopen2(group, d.name.c_str(), H5P_DEFAULT), H5Dclose)).attr<std::string>("unit");
      if (unit != d.unit) problem(fmt::format("{} has unit '{}', expected '{}'", path, unit, d.unit));
    }
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.id, &n, nullptr);
    return static_cast<std::size_t>(n);
  }

  void case_group(const h5::Group& cases, const std::string& name, std::size_t genes) {
    const std::string gpath = "/cases/" + name;
    Closer g{H5Gopen2(cases.id(), name.c_str(), H5P_DEFAULT), H5Gclose};
    if (g.id < 0) return problem(fmt::format("{} is not a group", gpath));
    for (LayoutItem a : case_attribute_layout()) {
      const std::size_t at = a.name.find("/@");
      if (at == std::string::npos) {
        attribute(g.id, gpath, a);
        continue;
      }
      const std::string sub = a.name.substr(0, at);
      a.name = a.name.substr(at + 2);
      if (H5Lexists(g.id, sub.c_str(), H5P_DEFAULT) <= 0) continue;  // reported with its datasets
      Closer s{H5Oopen(g.id, sub.c_str(), H5P_DEFAULT), H5Oclose};
      attribute(s.id, gpath + "/" + sub, a);
    }
    std::map<std::string, std::size_t> lengths;
    for (const LayoutItem& d : case_dataset_layout())
      if (auto n = length(g.id, gpath, d)) lengths[d.name] = *n;
    if (lengths.contains("genes") && lengths["genes"] != genes)
      problem(fmt::format("{}/genes has {} values, expected steer_points + 6 = {}", gpath, lengths["genes"], genes));
    for (const auto& set : same_length_sets()) {
      std::optional<std::size_t> first;
      for (const std::string& d : set) {
        if (!lengths.contains(d)) continue;
        if (!first)
          first = lengths[d];
        else if (lengths[d] != *first)
          problem(fmt::format("{}/{} has {} values, {}/{} has {}", gpath, d, lengths[d], gpath, set.front(), *first));
      }
    }
    ++report_.cases_checked;
  }

  SchemaReport run() {
    const h5::Group& root = f_.root();
    for (const LayoutItem& a : root_attribute_layout()) attribute(root.id(), "/", a);
    if (!report_.ok()) return report_;  // not worth going on without the identity attributes
    if (root.attr<std::string>("schema") != dataset_schema_name) problem("/: attribute 'schema' is not swerve-dataset");
    if (root.attr<std::int64_t>("schema_version") != dataset_schema_version)
      problem(fmt::format("/: schema_version {} is not {}", root.attr<std::int64_t>("schema_version"),
                          dataset_schema_version));
    std::size_t genes = 0;
    try {
      genes =
          json::parse(root.attr<std::string>("settings_json")).at("encoding").at("steer_points").get<std::size_t>() + 6;
    } catch (const std::exception&) {
      problem("/: settings_json is not JSON with encoding.steer_points");
    }
    table("summary", summary_layout());
    table("timing", timing_layout());
    const auto count = static_cast<std::size_t>(root.attr<std::int64_t>("case_count"));
    std::vector<std::uint64_t> index;
    if (tables_.contains("summary")) {
      const h5::Table& s = tables_["summary"];
      if (s.rows() != count) problem(fmt::format("/summary has {} rows, case_count is {}", s.rows(), count));
      if (s.fields.front().name == "case_index") index = s.get<std::uint64_t>("case_index");
      for (std::size_t k = 1; k < index.size(); ++k)
        if (index[k] <= index[k - 1]) {
          problem(fmt::format("/summary case_index is not increasing at row {}", k));
          break;
        }
    }
    if (tables_.contains("timing") && tables_["timing"].rows() != count)
      problem(fmt::format("/timing has {} rows, case_count is {}", tables_["timing"].rows(), count));
    if (!root.exists("cases")) {
      problem("/cases is missing");
      return report_;
    }
    const h5::Group cases = root.open_group("cases");
    const std::vector<std::string> names = cases.children();
    if (names.size() != count) problem(fmt::format("/cases has {} groups, case_count is {}", names.size(), count));
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (k < index.size() && names[k] != case_group_name(index[k]))
        problem(fmt::format("/cases/{} does not match the summary's case {} at row {}", names[k], index[k], k));
      case_group(cases, names[k], genes);
    }
    return report_;
  }

 private:
  const h5::File& f_;
  std::size_t max_;
  SchemaReport report_;
  std::map<std::string, h5::Table> tables_;
};

}  // namespace

nlohmann::ordered_json dataset_schema_json() {
  json j;
  j["schema"] = dataset_schema_name;
  j["schema_version"] = dataset_schema_version;
  j["description"] =
      "Layout of a swerve dataset (HDF5): solved collision-avoidance cases of a grid. Human description: "
      "schema/dataset.md. Generated by swerve (generator/sweep/dataset_schema.cpp); do not edit by hand.";
  j["types"] = {{"f64", "IEEE 754 double, little-endian"},
                {"i64", "signed 64-bit integer"},
                {"u64", "unsigned 64-bit integer"},
                {"i32", "signed 32-bit integer"},
                {"u8", "unsigned 8-bit integer (0/1 flags)"},
                {"str", "fixed-length null-padded UTF-8 string"},
                {"string", "attribute: a string (variable length)"},
                {"int64", "attribute: signed 64-bit integer scalar"},
                {"uint64", "attribute: unsigned 64-bit integer scalar"},
                {"float64", "attribute: double scalar"}};
  j["root_attributes"] = items_json(root_attribute_layout(), false);
  j["tables"] = json::array();
  j["tables"].push_back({{"path", "/summary"},
                         {"description", "compound table, one row per case in case order"},
                         {"field_unit_attributes", "units (array parallel to the fields) and <field>_unit"},
                         {"fields", items_json(summary_layout(), true)}});
  j["tables"].push_back({{"path", "/timing"},
                         {"description", "compound table, one row per case in case order; not reproducible"},
                         {"field_unit_attributes", "units (array parallel to the fields) and <field>_unit"},
                         {"fields", items_json(timing_layout(), true)}});
  j["cases"] = {{"path", "/cases"},
                {"group_name", "the case index, zero-padded to 6 digits (case_index of /summary)"},
                {"count", "case_count"},
                {"attributes", items_json(case_attribute_layout(), false)},
                {"dataset_attributes", {"unit", "description"}},
                {"datasets", items_json(case_dataset_layout(), true)},
                {"genes_length", "encoding.steer_points of settings_json + 6"},
                {"same_length", same_length_sets()}};
  j["non_reproducible"] = non_reproducible_paths();
  return j;
}

SchemaReport check_dataset(const h5::File& f, std::size_t max_reported) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return Checker(f, max_reported).run();
}

}  // namespace swerve
