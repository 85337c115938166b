#pragma once
// The model equations are written once, as templates over a "lane" type: plain
// double for the readable scalar path, xsimd::batch<float> to advance several
// optimiser members at once (generator/sim/batch_kernel.hpp). These overloads
// give both the same vocabulary.
#include <xsimd/xsimd.hpp>

#include <algorithm>
#include <cmath>

namespace swerve::lane {

inline double min(double a, double b) { return std::min(a, b); }
inline double max(double a, double b) { return std::max(a, b); }
inline double select(bool c, double a, double b) { return c ? a : b; }
inline double sqrt(double x) { return std::sqrt(x); }
inline double sin(double x) { return std::sin(x); }
inline double cos(double x) { return std::cos(x); }
inline void sincos(double x, double& s, double& c) { s = std::sin(x), c = std::cos(x); }
// tan x where its sine and cosine are already known: the float lanes divide
// them, the scalar path keeps std::tan (the reference's bits).
inline double tan(double x, double, double) { return std::tan(x); }
inline double atan(double x) { return std::atan(x); }
inline double atan2(double y, double x) { return std::atan2(y, x); }
inline double abs(double x) { return std::fabs(x); }

template <class A>
using floats = xsimd::batch<float, A>;

template <class A>
floats<A> min(const floats<A>& a, const floats<A>& b) {
  return xsimd::min(a, b);
}
template <class A>
floats<A> max(const floats<A>& a, const floats<A>& b) {
  return xsimd::max(a, b);
}
template <class A>
floats<A> select(const xsimd::batch_bool<float, A>& c, const floats<A>& a, const floats<A>& b) {
  return xsimd::select(c, a, b);
}
template <class A>
floats<A> sqrt(const floats<A>& x) {
  return xsimd::sqrt(x);
}
template <class A>
floats<A> atan(const floats<A>& x) {
  return xsimd::atan(x);
}
template <class A>
floats<A> atan2(const floats<A>& y, const floats<A>& x) {
  return xsimd::atan2(y, x);
}
template <class A>
floats<A> abs(const floats<A>& x) {
  return xsimd::abs(x);
}

// sin and cos of every lane by one Cody-Waite reduction by multiples of pi/2
// (pi/2 in three parts, exact products for |x| < 2^16 pi/2) and Cephes'
// single-precision polynomials on [-pi/4, pi/4]. xsimd's own sin picks its
// reduction by all() over the batch, so a lane's bits would depend on its
// neighbours' values and on the register width; here every lane does the
// same arithmetic, and the AVX2 and SSE2 kernels agree bit for bit
// (tests/test_batch.cpp, which also bounds the error against std::sin).
template <class A>
void sincos(const floats<A>& x, floats<A>& s, floats<A>& c) {
  using B = floats<A>;
  const B q = xsimd::nearbyint(x * B(0.636619772367581343f));
  const B r = ((x - q * B(1.5703125f)) - q * B(4.837512969970703125e-4f)) - q * B(7.54978995489188216e-8f);
  const B z = r * r;
  const B sin_r = r + r * z * (B(-1.6666654611e-1f) + z * (B(8.3321608736e-3f) + z * B(-1.9515295891e-4f)));
  const B cos_r = B(1.0f) - B(0.5f) * z +
                  z * z * (B(4.166664568298827e-2f) + z * (B(-1.388731625493765e-3f) + z * B(2.443315711809948e-5f)));
  const B quadrant = q - B(4.0f) * xsimd::floor(q * B(0.25f));  // q mod 4
  const auto odd = (quadrant == B(1.0f)) | (quadrant == B(3.0f));
  s = xsimd::select(odd, cos_r, sin_r);
  c = xsimd::select(odd, sin_r, cos_r);
  s = xsimd::select(quadrant >= B(2.0f), -s, s);
  c = xsimd::select((quadrant == B(1.0f)) | (quadrant == B(2.0f)), -c, c);
}
template <class A>
floats<A> sin(const floats<A>& x) {
  floats<A> s, c;
  sincos(x, s, c);
  return s;
}
template <class A>
floats<A> cos(const floats<A>& x) {
  floats<A> s, c;
  sincos(x, s, c);
  return c;
}
template <class A>
floats<A> tan(const floats<A>&, const floats<A>& sin_x, const floats<A>& cos_x) {
  return sin_x / cos_x;
}

}  // namespace swerve::lane
