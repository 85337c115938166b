#include "generator/sweep/grid_settings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <concepts>
#include <utility>
#include <vector>

#include "generator/io/vehicle_toml.hpp"
#include "generator/manoeuvre/settings_table.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace {

// Reads each row of the settings table (settings_table.hpp) from its section, if given.
class TomlReader {
 public:
  explicit TomlReader(TomlSection& root) {
    for (std::string_view name : {"solve", "objective", "optimiser"}) sections_.emplace_back(name, root.section(name));
  }

  void operator()(const SettingInfo& i, double& f) {
    if (auto [s, n] = find(i); n) f = number_of(*n, *s, i.key, i.check) * i.scale;
  }
  void operator()(const SettingInfo& i, std::optional<double>& f) {
    if (auto [s, n] = find(i); n) f = number_of(*n, *s, i.key, i.check) * i.scale;
  }
  void operator()(const SettingInfo& i, bool& f) {
    auto [s, n] = find(i);
    if (!n) return;
    const auto b = n->value_exact<bool>();
    if (!b) s->fail_at(*n, i.key, "expected true or false");
    f = *b;
  }
  template <std::integral I>
  void operator()(const SettingInfo& i, I& f) {
    auto [s, n] = find(i);
    if (!n) return;
    const auto v = n->value_exact<std::int64_t>();
    if (!v) s->fail_at(*n, i.key, fmt::format("expected an integer, got {}", type_name(*n)));
    if (const auto problem = i.check.problem(static_cast<double>(*v))) s->fail_at(*n, i.key, *problem);
    f = static_cast<I>(*v);
  }
  template <class E>
  void operator()(const SettingInfo& i, Choice<E> c) {
    auto [s, n] = find(i);
    if (!n) return;
    const auto v = n->value_exact<std::string>();
    if (!v) s->fail_at(*n, i.key, fmt::format("expected a string, got {}", type_name(*n)));
    const std::vector<std::string_view> names = c.names();
    if (std::find(names.begin(), names.end(), *v) == names.end())
      s->fail_at(*n, i.key, fmt::format("unknown value '{}' (expected one of: {})", *v, fmt::join(names, ", ")));
    c.value = c.parse(*v, s->dotted(i.key));
  }
  void operator()(const SettingInfo& i, Penalties p) {
    auto [s, n] = find(i);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) s->fail_at(*n, i.key, "expected a list of 3 numbers (the penalties of flags 1, 2 and 3)");
    for (std::size_t k = 0; k < 3; ++k) p.value[k] = number_of(*a->get(k), *s, i.key, i.check);
  }

  // Unknown keys in any of the sections.
  void finish() const {
    for (const auto& [name, s] : sections_)
      if (s) s->finish();
  }
  // The section's table, where a cross-field rule points.
  TomlSection* section(std::string_view name) {
    for (auto& [n, s] : sections_)
      if (n == name && s) return &*s;
    return nullptr;
  }

 private:
  std::pair<TomlSection*, const toml::node*> find(const SettingInfo& i) {
    TomlSection* s = section(i.section);
    return {s, s ? s->node(i.key) : nullptr};
  }
  std::vector<std::pair<std::string_view, std::optional<TomlSection>>> sections_;
};

// One section's lines of settings_sections_toml, collected row by row.
class TomlWriter {
 public:
  void operator()(const SettingInfo& i, const double& f) { line(i, number(f, i.scale)); }
  void operator()(const SettingInfo& i, const std::optional<double>& f) {
    if (f) return line(i, number(*f, i.scale));
    comment(i);
    text(i.section) += fmt::format("# {} =   (absent: {})\n", i.key, i.absent);
  }
  void operator()(const SettingInfo& i, const bool& f) { line(i, f ? "true" : "false"); }
  template <std::integral I>
  void operator()(const SettingInfo& i, const I& f) {
    line(i, fmt::format("{}", f));
  }
  template <class E>
  void operator()(const SettingInfo& i, Choice<E> c) {
    line(i, fmt::format("\"{}\"", to_string(c.value)));
  }
  void operator()(const SettingInfo& i, Penalties p) { line(i, fmt::format("[{}]", fmt::join(p.value, ", "))); }

  std::string text() const {
    std::string out;
    for (const auto& [name, body] : sections_) out += fmt::format("[{}]\n{}\n", name, body);
    return out;
  }

 private:
  // Degrees back from radians to 15 digits, so that a default of 3 degrees reads "3".
  static std::string number(double f, double scale) {
    return scale == 1.0 ? fmt::format("{}", f) : fmt::format("{:.15g}", f / scale);
  }
  void comment(const SettingInfo& i, std::string_view extra = {}) {
    std::string c = std::string(i.doc);
    if (!i.unit.empty()) c += fmt::format(" [{}]", i.unit);
    if (!extra.empty()) c += fmt::format("; {}", extra);
    text(i.section) += fmt::format("# {}\n", c);
  }
  void line(const SettingInfo& i, const std::string& value, std::string_view extra = {}) {
    comment(i, extra);
    text(i.section) += fmt::format("{} = {}\n", i.key, value);
  }
  std::string& text(std::string_view section) {
    for (auto& [name, body] : sections_)
      if (name == section) return body;
    return sections_.emplace_back(std::string(section), std::string()).second;
  }
  std::vector<std::pair<std::string, std::string>> sections_;
};

}  // namespace

void read_settings_sections(TomlSection& root, SolveSettings& s) {
  TomlReader reader(root);
  visit_settings(s, reader);
  reader.finish();
  const ObjectiveSettings& o = s.objective;
  if (!(o.weight_time + o.weight_lateral + o.weight_position > 0.0))
    reader.section("objective")->fail("weight_position", "the three weights must not all be 0");
  if (s.de.weight_f_lo > s.de.weight_f_hi)
    reader.section("optimiser")->fail("weight_f_lo", "must not exceed weight_f_hi");
  if (s.de.max_evaluations != 0 && s.de.max_evaluations < s.de.population)
    reader.section("optimiser")
        ->fail("max_evaluations", fmt::format("must be 0 (no budget) or at least the population {}", s.de.population));
  read_vehicle_sections(root, s.vehicle);
  if (s.output_interval_s < s.step_s)
    root.fail("solve",
              fmt::format("output_interval_s ({:g}) must not be below step_s ({:g})", s.output_interval_s, s.step_s));
  try {
    validate(s);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", root.file(), e.what()));
  }
}

std::string settings_sections_toml(const SolveSettings& s) {
  SolveSettings copy = s;
  TomlWriter writer;
  visit_settings(copy, writer);
  return writer.text();
}

void read_sensing_section(TomlSection& root, SensingSettings& s) {
  auto sec = root.section("sensing");
  if (!sec) return;
  sec->read("obstacle_noise", s.obstacle_noise, NumberCheck::between(0.0, 100.0));
  sec->read("obstacle_latency_s", s.obstacle_latency_s, NumberCheck::between(0.0, 2.0));
  sec->read("friction_bias", s.friction_bias, NumberCheck::between(-1.0, 1.0));
  if (std::abs(s.friction_bias) >= 1.0) sec->fail("friction_bias", "must be in (-1, 1)");
  sec->read("nominal_tyres", s.nominal_tyres);
  sec->read("estimate_lead_decel", s.estimate_lead_decel);
  sec->read("decel_filter_time_constant_s", s.decel_filter_time_constant_s, NumberCheck{0.0, 10.0, true});
  sec->finish();
}

}  // namespace swerve
