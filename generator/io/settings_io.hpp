#pragma once
// The readers and writers that walk a settings table (generator/util/setting.hpp):
//
//   SettingsTomlReader r(root);  visit_x(settings, r);  r.finish();   // a file's sections into settings
//   SettingsTomlWriter w;        visit_x(settings, w);  w.text();     // settings as TOML a file can take
//   SettingsJsonWriter j;        visit_x(settings, j);  j.json;       // the settings files store
//
// The reader checks types and ranges, names FILE:LINE and the dotted key in
// its errors, leaves absent keys as they are, and its finish() refuses keys no
// row knows in any section it opened.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "generator/io/toml_reader.hpp"
#include "generator/util/setting.hpp"

namespace swerve {

class SettingsTomlReader {
 public:
  explicit SettingsTomlReader(TomlSection& root) : root_(root) {}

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

  // The section at a dotted path, opened (and marked known) on first use; nullptr when the file has none.
  TomlSection* section(const std::string& dotted) {
    if (auto it = sections_.find(dotted); it != sections_.end()) return it->second ? &*it->second : nullptr;
    const std::size_t dot = dotted.rfind('.');
    TomlSection* parent = dot == std::string::npos ? &root_ : section(dotted.substr(0, dot));
    auto& slot =
        sections_
            .emplace(dotted, parent ? parent->section(dot == std::string::npos ? dotted : dotted.substr(dot + 1))
                                    : std::nullopt)
            .first->second;
    return slot ? &*slot : nullptr;
  }
  // Unknown keys in any section opened.
  void finish() const {
    for (const auto& [name, s] : sections_)
      if (s) s->finish();
  }

 private:
  std::pair<TomlSection*, const toml::node*> find(const SettingInfo& i) {
    TomlSection* s = section(std::string(i.section));
    return {s, s ? s->node(i.key) : nullptr};
  }
  TomlSection& root_;
  std::map<std::string, std::optional<TomlSection>, std::less<>> sections_;
};

class SettingsTomlWriter {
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

  // Every section in the order its first row came.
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
  void comment(const SettingInfo& i) { text(i.section) += fmt::format("# {}\n", described(i)); }
  void line(const SettingInfo& i, const std::string& value) {
    comment(i);
    text(i.section) += fmt::format("{} = {}\n", i.key, value);
  }
  std::string& text(std::string_view section) {
    for (auto& [name, body] : sections_)
      if (name == section) return body;
    return sections_.emplace_back(std::string(section), std::string()).second;
  }
  std::vector<std::pair<std::string, std::string>> sections_;
};

struct SettingsJsonWriter {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();

  template <class T>
  void operator()(const SettingInfo& i, const T& f) {
    slot(i) = f;
  }
  void operator()(const SettingInfo& i, const std::optional<double>& f) {
    if (f)
      slot(i) = *f;
    else
      slot(i) = std::string(i.absent);
  }
  template <class E>
  void operator()(const SettingInfo& i, Choice<E> c) {
    slot(i) = std::string(to_string(c.value));
  }
  void operator()(const SettingInfo& i, Penalties p) { slot(i) = p.value; }

 private:
  nlohmann::ordered_json& slot(const SettingInfo& i) {
    nlohmann::ordered_json* at = &json;
    for (std::string_view rest = i.group; !rest.empty();) {
      const std::size_t dot = rest.find('.');
      at = &(*at)[std::string(rest.substr(0, dot))];
      rest = dot == std::string_view::npos ? std::string_view() : rest.substr(dot + 1);
    }
    return (*at)[std::string(i.stored)];
  }
};

}  // namespace swerve
