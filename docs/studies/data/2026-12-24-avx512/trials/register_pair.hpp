#pragma once
// Two SIMD registers that act as one lane type, twice as wide: each operation
// is applied to both halves side by side. The model's derivative is a long
// chain of dependent operations (divisions, square roots, atan), so one
// register leaves most of the core's pipelines idle; two independent chains
// in flight fill them. Each lane still does exactly the same float
// operations, so a lane's bits do not change.
#include "generator/vehicle/lane_math.hpp"

namespace swerve {

template <class B>
struct RegisterPair {
  B lo, hi;
  RegisterPair() = default;
  RegisterPair(float v) : lo(v), hi(v) {}  // NOLINT: broadcasts a constant, as a batch does
  RegisterPair(const B& l, const B& h) : lo(l), hi(h) {}
  friend RegisterPair operator+(const RegisterPair& a, const RegisterPair& b) { return {a.lo + b.lo, a.hi + b.hi}; }
  friend RegisterPair operator-(const RegisterPair& a, const RegisterPair& b) { return {a.lo - b.lo, a.hi - b.hi}; }
  friend RegisterPair operator*(const RegisterPair& a, const RegisterPair& b) { return {a.lo * b.lo, a.hi * b.hi}; }
  friend RegisterPair operator/(const RegisterPair& a, const RegisterPair& b) { return {a.lo / b.lo, a.hi / b.hi}; }
  friend RegisterPair operator-(const RegisterPair& a) { return {-a.lo, -a.hi}; }
};

namespace lane {
template <class B>
RegisterPair<B> min(const RegisterPair<B>& a, const RegisterPair<B>& b) {
  return {min(a.lo, b.lo), min(a.hi, b.hi)};
}
template <class B>
RegisterPair<B> max(const RegisterPair<B>& a, const RegisterPair<B>& b) {
  return {max(a.lo, b.lo), max(a.hi, b.hi)};
}
template <class B>
RegisterPair<B> sqrt(const RegisterPair<B>& x) {
  return {sqrt(x.lo), sqrt(x.hi)};
}
template <class B>
RegisterPair<B> atan(const RegisterPair<B>& x) {
  return {atan(x.lo), atan(x.hi)};
}
template <class B>
RegisterPair<B> atan2(const RegisterPair<B>& y, const RegisterPair<B>& x) {
  return {atan2(y.lo, x.lo), atan2(y.hi, x.hi)};
}
template <class B>
void sincos(const RegisterPair<B>& x, RegisterPair<B>& s, RegisterPair<B>& c) {
  sincos(x.lo, s.lo, c.lo);
  sincos(x.hi, s.hi, c.hi);
}
template <class B>
RegisterPair<B> sin(const RegisterPair<B>& x) {
  return {sin(x.lo), sin(x.hi)};
}
template <class B>
RegisterPair<B> tan(const RegisterPair<B>& x, const RegisterPair<B>& s, const RegisterPair<B>& c) {
  return {tan(x.lo, s.lo, c.lo), tan(x.hi, s.hi, c.hi)};
}
}  // namespace lane

}  // namespace swerve
