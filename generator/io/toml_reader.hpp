#pragma once
// Strict reading of a TOML table into plain structs: every key must be known,
// every value of the right type and range. Errors are one line:
//   FILE:LINE: key 'section.key': PROBLEM
// Used by vehicle files, grids and scenario files alike.
#include <toml++/toml.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "generator/util/number_check.hpp"

namespace swerve {

class TomlSection {
 public:
  // `prefix` is the dotted path of this table ("" at the root) for messages.
  TomlSection(const toml::table& table, std::string prefix, std::string file);

  bool has(std::string_view key) const;
  void read(std::string_view key, double& out, NumberCheck check = {});
  // Left as it is when the key is absent.
  void read(std::string_view key, std::optional<double>& out, NumberCheck check = {});
  void read(std::string_view key, bool& out);
  void read(std::string_view key, std::string& out);
  void read(std::string_view key, int& out, NumberCheck check = {});
  // A sub-table (marked known); nullopt when absent. Throws if present but not a table.
  std::optional<TomlSection> section(std::string_view key);
  // The raw node, marked known (for lists and ranges the caller interprets).
  const toml::node* node(std::string_view key);
  // Throws on the first key that no read()/section()/node() asked for.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, std::string_view problem) const;
  [[noreturn]] void fail_at(const toml::node& where, std::string_view key, std::string_view problem) const;
  std::string dotted(std::string_view key) const;
  const std::string& file() const { return file_; }
  const toml::table& table() const { return table_; }

 private:
  const toml::node& require(std::string_view key) const;
  const toml::table& table_;
  std::string prefix_, file_;
  std::set<std::string, std::less<>> known_;
};

// Parses a file; a syntax error becomes InputError "FILE:LINE:COL: DESCRIPTION".
toml::table parse_toml_file(const std::string& path);
toml::table parse_toml_text(std::string_view text, const std::string& name);

// "a string", "a list", ... for messages.
std::string_view type_name(const toml::node& n);

// One number from a node with the check applied; used for list elements too.
double number_of(const toml::node& n, const TomlSection& where, std::string_view key, NumberCheck check = {});

}  // namespace swerve
