// libFuzzer target: the bytes as a file given to swerve (fuzz/entry_points.hpp: simulate_csv_input).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/entry_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swerve::fuzz::simulate_csv_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
