#include "generator/io/input_csv.hpp"

#include <fmt/format.h>

#include "generator/io/csv.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace {

const std::vector<std::string> input_columns = {"t_s", "steer_rad", "brake_n"};
const CsvOptions input_options{.reject_unknown_columns = true, .strictly_increasing = {"t_s"}};

InputTable checked_table(const CsvTable& csv, const std::string& file) {
  InputTable table{csv.column("t_s"), csv.column("steer_rad"), csv.column("brake_n")};
  for (std::size_t k = 0; k < table.brake_n.size(); ++k)
    if (table.brake_n[k] < 0.0)
      throw InputError(fmt::format("{}: row {}: brake_n must be >= 0 (got {})", file, k + 1, table.brake_n[k]));
  return table;
}

}  // namespace

InputTable read_input_csv(const std::filesystem::path& path) {
  return checked_table(read_numeric_csv(path, input_columns, input_options), path.string());
}

InputTable parse_input_csv(std::string_view text, const std::string& file) {
  return checked_table(parse_numeric_csv(text, file, input_columns, input_options), file);
}

double simulate_duration_s(const InputTable& table, std::optional<double> duration_s) {
  const double d = duration_s.value_or(table.t_s.back());
  if (!(d > 0.0 && d <= 600.0))
    throw InputError(
        fmt::format("--duration-s: must be in (0, 600] s (got {}; without the flag it is the "
                    "last row's time)",
                    d));
  return d;
}

}  // namespace swerve
