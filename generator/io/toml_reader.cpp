#include "generator/io/toml_reader.hpp"

#include <fmt/format.h>

#include <cmath>

#include "generator/util/error.hpp"

namespace swerve {

namespace {
std::string line_of(const toml::node& n) {
  const auto& src = n.source();
  return src.begin.line > 0 ? fmt::format("{}", src.begin.line) : std::string("?");
}
}  // namespace

std::string_view type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "a list";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}

TomlSection::TomlSection(const toml::table& table, std::string prefix, std::string file)
    : table_(table), prefix_(std::move(prefix)), file_(std::move(file)) {}

std::string TomlSection::dotted(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void TomlSection::fail_at(const toml::node& where, std::string_view key, std::string_view problem) const {
  throw InputError(fmt::format("{}:{}: key '{}': {}", file_, line_of(where), dotted(key), problem));
}

void TomlSection::fail(std::string_view key, std::string_view problem) const {
  if (const toml::node* n = table_.get(key)) fail_at(*n, key, problem);
  fail_at(table_, key, problem);
}

bool TomlSection::has(std::string_view key) const { return table_.contains(key); }

const toml::node& TomlSection::require(std::string_view key) const {
  const toml::node* n = table_.get(key);
  if (!n) fail(key, "missing");
  return *n;
}

double number_of(const toml::node& n, const TomlSection& where, std::string_view key, NumberCheck check) {
  double v;
  if (auto f = n.value_exact<double>()) {
    v = *f;
  } else if (auto i = n.value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else {
    where.fail_at(n, key, fmt::format("expected a number, got {}", type_name(n)));
  }
  if (!std::isfinite(v)) where.fail_at(n, key, "must be finite");
  if (const auto problem = check.problem(v)) where.fail_at(n, key, *problem);
  return v;
}

void TomlSection::read(std::string_view key, double& out, NumberCheck check) {
  known_.emplace(key);
  if (!has(key)) return;
  out = number_of(require(key), *this, key, check);
}

void TomlSection::read(std::string_view key, std::optional<double>& out, NumberCheck check) {
  known_.emplace(key);
  if (!has(key)) return;
  out = number_of(require(key), *this, key, check);
}

void TomlSection::read(std::string_view key, int& out, NumberCheck check) {
  known_.emplace(key);
  if (!has(key)) return;
  const toml::node& n = require(key);
  auto i = n.value_exact<int64_t>();
  if (!i) fail_at(n, key, "expected an integer");
  const double v = number_of(n, *this, key, check);
  if (v > 2e9 || v < -2e9) fail_at(n, key, "integer out of range");
  out = static_cast<int>(*i);
}

void TomlSection::read(std::string_view key, bool& out) {
  known_.emplace(key);
  if (!has(key)) return;
  const toml::node& n = require(key);
  auto b = n.value_exact<bool>();
  if (!b) fail_at(n, key, "expected true or false");
  out = *b;
}

void TomlSection::read(std::string_view key, std::string& out) {
  known_.emplace(key);
  if (!has(key)) return;
  const toml::node& n = require(key);
  auto s = n.value_exact<std::string>();
  if (!s) fail_at(n, key, "expected a string");
  out = *s;
}

std::optional<TomlSection> TomlSection::section(std::string_view key) {
  known_.emplace(key);
  const toml::node* n = table_.get(key);
  if (!n) return std::nullopt;
  const toml::table* t = n->as_table();
  if (!t) fail_at(*n, key, "expected a table");
  return TomlSection(*t, dotted(key), file_);
}

const toml::node* TomlSection::node(std::string_view key) {
  known_.emplace(key);
  return table_.get(key);
}

void TomlSection::finish() const {
  for (auto&& [k, v] : table_) {
    if (!known_.contains(k.str())) fail_at(v, k.str(), "unknown key");
  }
}

toml::table parse_toml_text(std::string_view text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(
        fmt::format("{}:{}:{}: {}", name, e.source().begin.line, e.source().begin.column, e.description()));
  }
}

toml::table parse_toml_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    if (e.source().begin.line == 0) throw InputError(fmt::format("{}: {}", path, e.description()));
    throw InputError(
        fmt::format("{}:{}:{}: {}", path, e.source().begin.line, e.source().begin.column, e.description()));
  }
}

}  // namespace swerve
