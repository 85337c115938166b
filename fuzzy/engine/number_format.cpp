#include "fuzzy/engine/number_format.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "generator/util/error.hpp"

namespace swerve::fuzzy {

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  return fmt::format("{}", x);
}

bool parse_number(std::string_view text, double& out) {
  // from_chars knows only a leading '-'; allow one '+' in its place.
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && (text.front() == '-' || text.front() == '+')) return false;
  }
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc{} && ptr == end;
}

std::vector<double> parse_number_list(std::string_view text, std::size_t count, std::string_view expected,
                                      std::string_view option) {
  std::vector<double> v;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find(',', pos), text.size());
    double x = 0.0;
    if (!parse_number(text.substr(pos, end - pos), x) || !std::isfinite(x) || v.size() == count) break;
    v.push_back(x);
    pos = end + 1;
  }
  if (pos <= text.size() || v.size() != count)
    throw InputError(fmt::format("{}: expected {} (got '{}')", option, expected, text));
  return v;
}

}  // namespace swerve::fuzzy
