#pragma once
// Hyper-dual numbers f + f1 e1 + f2 e2 + f12 e1 e2 (e1^2 = e2^2 = 0): one evaluation gives a
// function, two first derivatives and the mixed second derivative, all exact to rounding
// (Fike & Alonso 2011). The tests differentiate T and V with them, independently of the model.

#include <cmath>

namespace leanguard::model::testing {

struct HyperDual {
  double f = 0.0;
  double f1 = 0.0;
  double f2 = 0.0;
  double f12 = 0.0;

  HyperDual() = default;
  HyperDual(double value) : f(value) {}  // NOLINT: constants mix freely with variables
  HyperDual(double value, double d1, double d2, double d12) : f(value), f1(d1), f2(d2), f12(d12) {}
};

inline HyperDual operator+(const HyperDual& a, const HyperDual& b) {
  return {a.f + b.f, a.f1 + b.f1, a.f2 + b.f2, a.f12 + b.f12};
}
inline HyperDual operator-(const HyperDual& a, const HyperDual& b) {
  return {a.f - b.f, a.f1 - b.f1, a.f2 - b.f2, a.f12 - b.f12};
}
inline HyperDual operator-(const HyperDual& a) {
  return {-a.f, -a.f1, -a.f2, -a.f12};
}
inline HyperDual operator*(const HyperDual& a, const HyperDual& b) {
  return {a.f * b.f, a.f * b.f1 + a.f1 * b.f, a.f * b.f2 + a.f2 * b.f,
          a.f * b.f12 + a.f1 * b.f2 + a.f2 * b.f1 + a.f12 * b.f};
}
inline HyperDual sin(const HyperDual& a) {
  const double s = std::sin(a.f);
  const double c = std::cos(a.f);
  return {s, c * a.f1, c * a.f2, c * a.f12 - s * a.f1 * a.f2};
}
inline HyperDual cos(const HyperDual& a) {
  const double s = std::sin(a.f);
  const double c = std::cos(a.f);
  return {c, -s * a.f1, -s * a.f2, -s * a.f12 - c * a.f1 * a.f2};
}

}  // namespace leanguard::model::testing
