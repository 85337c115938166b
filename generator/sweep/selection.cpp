#include "generator/sweep/selection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "generator/util/error.hpp"

namespace swerve {

CaseSelection parse_case_selection(std::string_view text, std::string_view flag) {
  CaseSelection s;
  if (text == "all") return s;
  std::vector<std::string_view> parts;
  std::size_t from = 0;
  for (;;) {
    const std::size_t colon = text.find(':', from);
    parts.push_back(text.substr(from, colon == std::string_view::npos ? std::string_view::npos : colon - from));
    if (colon == std::string_view::npos) break;
    from = colon + 1;
  }
  if (parts.size() < 2 || parts.size() > 3)
    throw InputError(fmt::format("{}: '{}' is not a slice START:STOP[:STEP] (e.g. 0:200 or ::50)", flag, text));
  auto number = [&](std::string_view p, std::size_t fallback) {
    if (p.empty()) return fallback;
    std::size_t v = 0;
    auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v);
    if (ec != std::errc() || end != p.data() + p.size())
      throw InputError(fmt::format("{}: '{}' in '{}' is not a non-negative integer", flag, p, text));
    return v;
  };
  s.start = number(parts[0], 0);
  s.stop = number(parts[1], s.stop);
  if (parts.size() == 3) s.step = number(parts[2], 1);
  if (s.step == 0) throw InputError(fmt::format("{}: the step of '{}' must be at least 1", flag, text));
  return s;
}

std::vector<std::size_t> selected_cases(const CaseSelection& s, std::size_t total, std::string_view flag) {
  std::vector<std::size_t> out;
  for (std::size_t i = s.start; i < std::min(s.stop, total); i += s.step) out.push_back(i);
  if (out.empty())
    throw InputError(
        fmt::format("{}: the slice {} selects no case of the grid's {}", flag, canonical_selection(s, total), total));
  return out;
}

std::string canonical_selection(const CaseSelection& s, std::size_t total) {
  if (s.all()) return "all";
  return fmt::format("{}:{}:{}", s.start, std::min(s.stop, total), s.step);
}

}  // namespace swerve
