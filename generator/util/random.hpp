#pragma once
// A small seeded generator whose output is the same on every platform and
// standard library: a case's answer must not depend on where it was computed.
// std::uniform_*_distribution is deliberately not used (its algorithm is
// implementation-defined). xoshiro256** (Blackman & Vigna 2018), seeded by
// splitmix64 so that any 64-bit seed, including 0, gives a good state.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

namespace swerve {

// splitmix64's output function: a bijective 64-bit mixer with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;

// A seed for one case from the grid's seed and the case's own parameters, so a
// case gets the same stream whatever the sweep order or thread count. -0.0 is
// hashed as +0.0 (the same case written two ways must get the same seed); the
// position of each value matters, and so does the count.
inline std::uint64_t derive_seed(std::uint64_t base, std::span<const double> values) noexcept {
  std::uint64_t h = mix64(base ^ 0x5EED5EED5EED5EEDULL);
  std::uint64_t position = 0;
  for (double v : values) {
    if (v == 0.0) v = 0.0;  // folds -0.0 onto +0.0
    ++position;
    h = mix64(h ^ mix64(std::bit_cast<std::uint64_t>(v) + position * kGoldenGamma));
  }
  return mix64(h ^ position);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) noexcept {
    std::uint64_t x = seed;
    for (auto& s : state_) {
      x += kGoldenGamma;
      s = mix64(x);
    }
  }

  std::uint64_t next() noexcept {
    const std::uint64_t result = std::rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = std::rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) on the 2^-53 grid; every value is exactly k·2^-53, so
  // 1 − u is exact too (tests rely on that for mirror symmetry).
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

  // Unbiased integer in [0, n) by rejection of the short top range; n == 0 gives 0.
  std::uint64_t below(std::uint64_t n) noexcept {
    if (n == 0) return 0;
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    for (;;) {
      const std::uint64_t r = next();
      if (r >= threshold) return r % n;
    }
  }

  std::size_t index(std::size_t n) noexcept { return static_cast<std::size_t>(below(n)); }

 private:
  std::uint64_t state_[4];
};

// Standard normal draws by Box-Muller from an Rng, so noisy runs give the
// same bytes everywhere (std::normal_distribution's algorithm is not fixed).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) noexcept : rng_(seed) {}
  double operator()() noexcept {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - rng_.uniform();  // (0, 1]
    const double u2 = rng_.uniform();
    const double r = std::sqrt(-2.0 * std::log(u1)), a = 2.0 * 3.14159265358979323846 * u2;
    spare_ = r * std::sin(a);
    have_spare_ = true;
    return r * std::cos(a);
  }

 private:
  Rng rng_;
  double spare_ = 0.0;
  bool have_spare_ = false;
};

}  // namespace swerve
