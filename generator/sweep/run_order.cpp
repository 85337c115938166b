#include "generator/sweep/run_order.hpp"

#include <algorithm>

namespace swerve {
namespace {

// SplitMix64's finaliser: a fixed, well-mixed permutation of the case indices.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::vector<std::pair<std::uint64_t, std::size_t>> run_order(std::vector<std::pair<std::uint64_t, std::size_t>> cases) {
  std::sort(cases.begin(), cases.end(), [](const auto& a, const auto& b) {
    const std::uint64_t ka = mix(a.second), kb = mix(b.second);
    return ka != kb ? ka < kb : a.second < b.second;
  });
  const auto tail = cases.begin() + static_cast<std::ptrdiff_t>(cases.size() - (cases.size() + 4) / 5);
  std::sort(tail, cases.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  return cases;
}

}  // namespace swerve
