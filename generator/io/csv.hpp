#pragma once
// Strict CSV for numeric tables with a header line: scenario lists, grids,
// traces. Comma-separated, no quoting; spaces/tabs around a field, a UTF-8 BOM,
// CRLF line ends and blank lines are tolerated. Every value must be a finite
// number ("nan", "inf", empty fields are errors) and there must be at least one
// data row. Errors throw InputError as "file:line: column k 'name': problem"
// (lines and columns 1-based).
//
//   CsvTable t = read_numeric_csv("scenarios.csv", {"speed_mps", "gap_m"},
//                                 {.reject_unknown_columns = true, .strictly_increasing = {}});
//   const std::vector<double>& v = t.column("speed_mps");
//   write_numeric_csv("trace.csv", t);   // shortest round-trip decimals, atomically
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace swerve {

struct CsvTable {
  std::vector<std::string> names;            // in file order
  std::vector<std::vector<double>> columns;  // parallel to names
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  bool has(std::string_view name) const;
  const std::vector<double>& column(std::string_view name) const;  // std::out_of_range if absent
};

struct CsvOptions {
  bool reject_unknown_columns = false;           // columns not in required_columns are errors
  std::vector<std::string> strictly_increasing;  // these columns must rise row to row (and are required)
};

CsvTable read_numeric_csv(const std::filesystem::path& path, const std::vector<std::string>& required_columns,
                          const CsvOptions& options = {});
// The same on text already read; `file` names it in messages.
CsvTable parse_numeric_csv(std::string_view text, const std::string& file,
                           const std::vector<std::string>& required_columns, const CsvOptions& options = {});

// Writes through AtomicOutput. Names must be non-empty, unique, without commas,
// quotes, line breaks or surrounding spaces, and columns of equal length
// (std::invalid_argument otherwise). Non-finite values are written as nan/inf,
// which read_numeric_csv refuses by design.
void write_numeric_csv(const std::filesystem::path& path, const CsvTable& table);

}  // namespace swerve
