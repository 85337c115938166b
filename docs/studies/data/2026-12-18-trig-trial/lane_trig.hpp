#pragma once
// Trial (not kept): atan, atan2 and sin as polynomials over +, *, / and
// select. atan: |x| reduced to [0, tan(pi/8)] by one of x, (|x|-1)/(|x|+1),
// -1/|x| (one division), then t P(t^2), P of degree 10; sin: t = x - k pi,
// k = round(x/pi), then (-1)^k t Q(t^2), Q of degree 8. Coefficients from
// fit.py (weighted least squares at Chebyshev nodes, 50-digit mpmath).
#include <xsimd/xsimd.hpp>

#include <cmath>

namespace trial {

inline double select(bool c, double a, double b) { return c ? a : b; }
template <class A>
xsimd::batch<double, A> select(const xsimd::batch_bool<double, A>& c, const xsimd::batch<double, A>& a,
                               const xsimd::batch<double, A>& b) {
  return xsimd::select(c, a, b);
}
inline double abs(double x) { return std::fabs(x); }
template <class A> xsimd::batch<double, A> abs(const xsimd::batch<double, A>& x) { return xsimd::abs(x); }
inline double nearest(double x) { return std::nearbyint(x); }
template <class A> xsimd::batch<double, A> nearest(const xsimd::batch<double, A>& x) { return xsimd::nearbyint(x); }
inline double copysign(double m, double s) { return std::copysign(m, s); }
template <class A>
xsimd::batch<double, A> copysign(const xsimd::batch<double, A>& m, const xsimd::batch<double, A>& s) {
  return xsimd::copysign(m, s);
}

template <class T>
T poly_atan(const T& x) {
  constexpr double pi_2 = 1.5707963267948966, pi_4 = 0.7853981633974483;
  const T ax = abs(x);
  const auto big = ax > T(2.414213562373095);
  const auto mid = ax > T(0.41421356237309503);
  const T num = select(big, T(-1.0), select(mid, ax - 1.0, ax));
  const T den = select(big, ax, select(mid, ax + 1.0, T(1.0)));
  const T offset = select(big, T(pi_2), select(mid, T(pi_4), T(0.0)));
  const T t = num / den;
  const T z = t * t;
  T p = T(0.02114282795405936);
  p = p * z + -0.043486934438068184;
  p = p * z + 0.05688583712710041;
  p = p * z + -0.06640281421077107;
  p = p * z + 0.07689959311291694;
  p = p * z + -0.09090773515721326;
  p = p * z + 0.11111106200822037;
  p = p * z + -0.1428571418151725;
  p = p * z + 0.1999999999886241;
  p = p * z + -0.33333333333328474;
  p = p * z + 1.0;
  return copysign(offset + t * p, x);
}

template <class T>
T poly_atan2(const T& y, const T& x) {
  constexpr double pi = 3.141592653589793;
  const auto at_origin = (x == T(0.0)) & (y == T(0.0));
  const T q = poly_atan(select(at_origin, T(0.0), y / x));
  const T r = select(x < T(0.0), q + copysign(T(pi), y), q);
  return select(at_origin, T(0.0), r);
}

template <class T>
T poly_sin(const T& x) {
  constexpr double pi_hi = 3.141592653589793, pi_lo = 1.2246467991473532e-16, inv_pi = 0.3183098861837907;
  const T k = nearest(x * inv_pi);
  const T t = (x - k * pi_hi) - k * pi_lo;
  const T z = t * t;
  T q = T(2.7204718478971282e-15);
  q = q * z + -7.642917081474e-13;
  q = q * z + 1.6058936460814087e-10;
  q = q * z + -2.5052106797645833e-08;
  q = q * z + 2.7557319210145323e-06;
  q = q * z + -0.0001984126984120179;
  q = q * z + 0.008333333333333165;
  q = q * z + -0.16666666666666666;
  q = q * z + 1.0;
  const T s = t * q;
  const T odd = k - 2.0 * nearest(0.5 * k - 0.25);
  return select(odd > T(0.5), -s, s);
}

}  // namespace trial
