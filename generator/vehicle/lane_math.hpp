#pragma once
// The model equations are written once, as templates over a "lane" type: plain
// double for the readable scalar path, xsimd::batch<double> to advance several
// optimiser members at once. These overloads give both the same vocabulary.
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
inline double tan(double x) { return std::tan(x); }
inline double atan(double x) { return std::atan(x); }
inline double atan2(double y, double x) { return std::atan2(y, x); }
inline double abs(double x) { return std::fabs(x); }

template <class A> xsimd::batch<double, A> min(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b) { return xsimd::min(a, b); }
template <class A> xsimd::batch<double, A> max(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b) { return xsimd::max(a, b); }
template <class A>
xsimd::batch<double, A> select(const xsimd::batch_bool<double, A>& c, const xsimd::batch<double, A>& a,
                               const xsimd::batch<double, A>& b) {
  return xsimd::select(c, a, b);
}
template <class A> xsimd::batch<double, A> sqrt(const xsimd::batch<double, A>& x) { return xsimd::sqrt(x); }
template <class A> xsimd::batch<double, A> sin(const xsimd::batch<double, A>& x) { return xsimd::sin(x); }
template <class A> xsimd::batch<double, A> cos(const xsimd::batch<double, A>& x) { return xsimd::cos(x); }
template <class A> xsimd::batch<double, A> tan(const xsimd::batch<double, A>& x) { return xsimd::tan(x); }
template <class A> xsimd::batch<double, A> atan(const xsimd::batch<double, A>& x) { return xsimd::atan(x); }
template <class A>
xsimd::batch<double, A> atan2(const xsimd::batch<double, A>& y, const xsimd::batch<double, A>& x) {
  return xsimd::atan2(y, x);
}
template <class A> xsimd::batch<double, A> abs(const xsimd::batch<double, A>& x) { return xsimd::abs(x); }

}  // namespace swerve::lane
