#include "fuzzy/number_format.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>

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

}  // namespace swerve::fuzzy
