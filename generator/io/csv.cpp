#include "generator/io/csv.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "generator/io/atomic_file.hpp"
#include "generator/util/error.hpp"

namespace swerve {
namespace {

std::string_view trim(std::string_view s) {
  auto is_space = [](char c) { return c == ' ' || c == '\t'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

bool CsvTable::has(std::string_view name) const { return std::find(names.begin(), names.end(), name) != names.end(); }

const std::vector<double>& CsvTable::column(std::string_view name) const {
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::out_of_range(fmt::format("csv table has no column '{}'", name));
  return columns[static_cast<std::size_t>(it - names.begin())];
}

CsvTable read_numeric_csv(const std::filesystem::path& path, const std::vector<std::string>& required_columns,
                          const CsvOptions& options) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    throw InputError(
        fmt::format("{}: cannot open ({})", file, std::filesystem::exists(path, ec) ? "unreadable" : "no such file"));
  }
  if (std::filesystem::is_directory(path)) throw InputError(file + ": is a directory, not a CSV file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file + ": read error");
  return parse_numeric_csv(text.str(), file, required_columns, options);
}

CsvTable parse_numeric_csv(std::string_view input, const std::string& file,
                           const std::vector<std::string>& required_columns, const CsvOptions& options) {
  CsvTable table;
  std::vector<std::string> required = required_columns;
  for (const std::string& c : options.strictly_increasing)
    if (std::find(required.begin(), required.end(), c) == required.end()) required.push_back(c);
  std::vector<bool> increasing;

  std::size_t line_no = 0;
  bool have_header = false;
  // Lines as std::getline splits them: at '\n', the last one without it.
  for (std::size_t pos = 0; pos < input.size();) {
    const std::size_t nl = input.find('\n', pos);
    std::string_view text = input.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? input.size() : nl + 1;
    ++line_no;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (line_no == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    if (trim(text).empty()) continue;
    std::vector<std::string_view> fields = split(text);

    if (!have_header) {
      have_header = true;
      std::set<std::string_view> seen;
      for (std::size_t k = 0; k < fields.size(); ++k) {
        std::string_view name = fields[k];
        if (name.empty()) throw InputError(fmt::format("{}:{}: column {}: empty column name", file, line_no, k + 1));
        if (!seen.insert(name).second)
          throw InputError(fmt::format("{}:{}: column {} '{}': duplicate column name", file, line_no, k + 1, name));
        bool known = std::find(required.begin(), required.end(), name) != required.end();
        if (options.reject_unknown_columns && !known)
          throw InputError(fmt::format("{}:{}: column {} '{}': unknown column (expected: {})", file, line_no, k + 1,
                                       name, fmt::join(required, ", ")));
        table.names.emplace_back(name);
        increasing.push_back(std::find(options.strictly_increasing.begin(), options.strictly_increasing.end(), name) !=
                             options.strictly_increasing.end());
      }
      for (const std::string& r : required)
        if (!table.has(r)) throw InputError(fmt::format("{}:{}: missing required column '{}'", file, line_no, r));
      table.columns.resize(table.names.size());
      continue;
    }

    if (fields.size() != table.names.size())
      throw InputError(
          fmt::format("{}:{}: expected {} fields, found {}", file, line_no, table.names.size(), fields.size()));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string& name = table.names[k];
      double v = 0;
      if (fields[k].empty())
        throw InputError(fmt::format("{}:{}: column {} '{}': empty field", file, line_no, k + 1, name));
      if (!parse_double(fields[k], v))
        throw InputError(
            fmt::format("{}:{}: column {} '{}': '{}' is not a number", file, line_no, k + 1, name, fields[k]));
      if (!std::isfinite(v))
        throw InputError(
            fmt::format("{}:{}: column {} '{}': '{}' is not a finite number", file, line_no, k + 1, name, fields[k]));
      std::vector<double>& col = table.columns[k];
      if (increasing[k] && !col.empty() && !(v > col.back()))
        throw InputError(
            fmt::format("{}:{}: column {} '{}': {} does not exceed the previous value {} (values must "
                        "increase strictly)",
                        file, line_no, k + 1, name, v, col.back()));
      col.push_back(v);
    }
  }
  if (!have_header) throw InputError(file + ": empty file (no header line)");
  if (table.rows() == 0) throw InputError(fmt::format("{}: header but no data rows", file));
  return table;
}

void write_numeric_csv(const std::filesystem::path& path, const CsvTable& table) {
  if (table.names.size() != table.columns.size())
    throw std::invalid_argument(fmt::format("write_numeric_csv {}: {} names for {} columns", path.string(),
                                            table.names.size(), table.columns.size()));
  std::set<std::string_view> seen;
  for (std::size_t k = 0; k < table.names.size(); ++k) {
    const std::string& n = table.names[k];
    if (n.empty() || n.find_first_of(",\"\r\n") != std::string::npos || trim(n) != n || !seen.insert(n).second)
      throw std::invalid_argument(
          fmt::format("write_numeric_csv {}: bad or duplicate column name '{}'", path.string(), n));
    if (table.columns[k].size() != table.rows())
      throw std::invalid_argument(fmt::format("write_numeric_csv {}: column '{}' has {} rows, expected {}",
                                              path.string(), n, table.columns[k].size(), table.rows()));
  }
  fmt::memory_buffer buf;
  fmt::format_to(std::back_inserter(buf), "{}\n", fmt::join(table.names, ","));
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t k = 0; k < table.columns.size(); ++k) {
      if (k) buf.push_back(',');
      fmt::format_to(std::back_inserter(buf), "{}", table.columns[k][r]);
    }
    buf.push_back('\n');
  }
  AtomicOutput out(path);
  std::FILE* f = std::fopen(out.temp().c_str(), "wb");
  if (!f) throw InputError(fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno)));
  bool ok = std::fwrite(buf.data(), 1, buf.size(), f) == buf.size();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) throw InputError(fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno)));
  out.commit();
}

}  // namespace swerve
