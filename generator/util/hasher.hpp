#pragma once
// A 128-bit fingerprint of a byte stream from two 64-bit mixing lanes
// (splitmix64's mixer): a check for equality, not a cryptographic hash.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "generator/util/random.hpp"

namespace swerve {

class Hasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; i += 8) {
      std::uint64_t w = 0;
      std::memcpy(&w, p + i, std::min<std::size_t>(8, n - i));
      word(w);
    }
    word(n);  // length-delimited: "ab"+"c" differs from "a"+"bc"
  }
  void text(std::string_view s) { bytes(s.data(), s.size()); }
  std::string hex() const { return fmt::format("{:016x}{:016x}", mix64(a_ ^ count_), mix64(b_ + count_)); }

 private:
  void word(std::uint64_t w) {
    ++count_;
    a_ = mix64(a_ ^ (w + count_ * kGoldenGamma));
    b_ = mix64(b_ + std::rotl(w, 29) + 0x632BE59BD9B4E019ULL) ^ a_;
  }
  std::uint64_t a_ = 0x243F6A8885A308D3ULL, b_ = 0x13198A2E03707344ULL, count_ = 0;
};

}  // namespace swerve
