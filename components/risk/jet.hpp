#pragma once
// Forward-mode automatic differentiation with N directions, just enough arithmetic for the
// section 7 balance. Why: the Newton steps need dF/dphi and the paper's roll rate needs
// dF/dkappa, dF/du and dF/dphi_r at the same point; one jet evaluation gives all of them exactly
// and costs one sincos, where finite differences would cost a sincos per direction and lose
// half the digits.

#include <array>
#include <cmath>

namespace leanguard::risk::detail {

template <int N>
struct Jet {
  double a = 0.0;
  std::array<double, N> d{};

  static Jet constant(double value) {
    Jet j;
    j.a = value;
    return j;
  }
  static Jet variable(double value, int index) {
    Jet j;
    j.a = value;
    j.d[static_cast<std::size_t>(index)] = 1.0;
    return j;
  }
};

template <int N>
inline Jet<N> operator+(const Jet<N>& x, const Jet<N>& y) {
  Jet<N> z;
  z.a = x.a + y.a;
  for (int i = 0; i < N; ++i) z.d[i] = x.d[i] + y.d[i];
  return z;
}
template <int N>
inline Jet<N> operator-(const Jet<N>& x, const Jet<N>& y) {
  Jet<N> z;
  z.a = x.a - y.a;
  for (int i = 0; i < N; ++i) z.d[i] = x.d[i] - y.d[i];
  return z;
}
template <int N>
inline Jet<N> operator-(const Jet<N>& x) {
  Jet<N> z;
  z.a = -x.a;
  for (int i = 0; i < N; ++i) z.d[i] = -x.d[i];
  return z;
}
template <int N>
inline Jet<N> operator*(const Jet<N>& x, const Jet<N>& y) {
  Jet<N> z;
  z.a = x.a * y.a;
  for (int i = 0; i < N; ++i) z.d[i] = x.d[i] * y.a + x.a * y.d[i];
  return z;
}
template <int N>
inline Jet<N> operator/(const Jet<N>& x, const Jet<N>& y) {
  Jet<N> z;
  z.a = x.a / y.a;
  const double inv = 1.0 / y.a;
  for (int i = 0; i < N; ++i) z.d[i] = (x.d[i] - z.a * y.d[i]) * inv;
  return z;
}
template <int N>
inline Jet<N> operator+(const Jet<N>& x, double y) {
  Jet<N> z = x;
  z.a += y;
  return z;
}
template <int N>
inline Jet<N> operator+(double y, const Jet<N>& x) {
  return x + y;
}
template <int N>
inline Jet<N> operator-(const Jet<N>& x, double y) {
  Jet<N> z = x;
  z.a -= y;
  return z;
}
template <int N>
inline Jet<N> operator-(double y, const Jet<N>& x) {
  Jet<N> z = -x;
  z.a += y;
  return z;
}
template <int N>
inline Jet<N> operator*(const Jet<N>& x, double y) {
  Jet<N> z;
  z.a = x.a * y;
  for (int i = 0; i < N; ++i) z.d[i] = x.d[i] * y;
  return z;
}
template <int N>
inline Jet<N> operator*(double y, const Jet<N>& x) {
  return x * y;
}
template <int N>
inline Jet<N> operator/(const Jet<N>& x, double y) {
  return x * (1.0 / y);
}

template <int N>
inline Jet<N> operator/(double x, const Jet<N>& y) {
  return Jet<N>::constant(x) / y;
}

// sin and cos of one jet with one libm call.
template <int N>
inline void sin_cos(const Jet<N>& x, Jet<N>& s, Jet<N>& c) {
  const double sv = std::sin(x.a);
  const double cv = std::cos(x.a);
  s.a = sv;
  c.a = cv;
  for (int i = 0; i < N; ++i) {
    s.d[i] = cv * x.d[i];
    c.d[i] = -sv * x.d[i];
  }
}
inline void sin_cos(double x, double& s, double& c) {
  s = std::sin(x);
  c = std::cos(x);
}

inline double value(double x) {
  return x;
}
template <int N>
inline double value(const Jet<N>& x) {
  return x.a;
}

}  // namespace leanguard::risk::detail
