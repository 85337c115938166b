// The isolated cost of xsimd's functions and the trial polynomials on AVX2 (20M calls each).
//   g++ -std=c++20 -O3 -mavx2 -ffp-contract=off mb.cpp -o mb && ./mb
#include <xsimd/xsimd.hpp>
#include <chrono>
#include <cstdio>
#include "lane_trig.hpp"
using B = xsimd::batch<double, xsimd::avx2>;
template <class F> double bench(F f) {
  B acc(0.0); B x{0.1, 0.2, 0.3, 0.4};
  auto t0 = std::chrono::steady_clock::now();
  const int N = 20000000;
  for (int i = 0; i < N; ++i) { acc = acc + f(x); x = x + 1e-9; }
  auto t1 = std::chrono::steady_clock::now();
  volatile double s = xsimd::hadd(acc); (void)s;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / N;
}
int main() {
  printf("xsimd atan  %.2f ns\n", bench([](B x){ return xsimd::atan(x * 3.0); }));
  printf("poly  atan  %.2f ns\n", bench([](B x){ return trial::poly_atan(x * 3.0); }));
  printf("xsimd sin   %.2f ns\n", bench([](B x){ return xsimd::sin(x * 7.0); }));
  printf("poly  sin   %.2f ns\n", bench([](B x){ return trial::poly_sin(x * 7.0); }));
  printf("xsimd atan2 %.2f ns\n", bench([](B x){ return xsimd::atan2(x, x + 20.0); }));
  printf("poly  atan2 %.2f ns\n", bench([](B x){ return trial::poly_atan2(x, x + 20.0); }));
  printf("xsimd cos   %.2f ns\n", bench([](B x){ return xsimd::cos(x); }));
  printf("xsimd tan   %.2f ns\n", bench([](B x){ return xsimd::tan(x); }));
  printf("div         %.2f ns\n", bench([](B x){ return B(1.0) / (x + 2.0); }));
}
