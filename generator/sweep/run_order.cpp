#include "generator/sweep/run_order.hpp"

#include <algorithm>

#include "generator/util/random.hpp"

namespace swerve {
namespace {

// splitmix64's output for state x: a fixed, well-mixed permutation of the case indices.
std::uint64_t mix(std::uint64_t x) { return mix64(x + kGoldenGamma); }

}  // namespace

std::vector<std::pair<std::uint64_t, std::size_t>> run_order(std::vector<std::pair<std::uint64_t, std::size_t>> cases) {
  std::sort(cases.begin(), cases.end(), [](const auto& a, const auto& b) {
    const std::uint64_t ka = mix(a.second), kb = mix(b.second);
    return ka != kb ? ka < kb : a.second < b.second;
  });
  const auto tail = cases.begin() + static_cast<std::ptrdiff_t>(cases.size() - (cases.size() + 4) / 5);
  std::sort(tail, cases.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  return cases;
}

}  // namespace swerve
