#pragma once
// Composite Gauss-Legendre quadrature. Clothoids and polynomial curves have no elementary
// position formula; integrating their smooth heading (or speed) with a 10-point rule on short
// pieces is exact to rounding, has no small-parameter singularity (unlike Fresnel's
// completion of the square when the sharpness tends to 0) and costs a fixed number of
// evaluations, so results are deterministic and never depend on a step history.

#include <array>
#include <cstddef>

namespace leanguard::road::quadrature {

// A plain 2-vector with value-initialised members, so that sums start at exactly zero.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator*(double k, Vec2 v) {
  return {k * v.x, k * v.y};
}

inline constexpr std::array<double, 5> kNodes = {
    0.1488743389816312108848260, 0.4333953941292471907992659, 0.6794095682990244062343274,
    0.8650633666889845107320967, 0.9739065285171717200779640};
inline constexpr std::array<double, 5> kWeights = {
    0.2955242247147528701738930, 0.2692667193099963550912269, 0.2190863625159820439955349,
    0.1494513491505805931457763, 0.0666713443086881375935688};

// Integral of f over [a, b] split into `pieces` equal parts; f returns a value type that
// supports + and scalar *.
template <typename F>
auto integrate(F&& f, double a, double b, std::size_t pieces) {
  const double h = (b - a) / static_cast<double>(pieces);
  decltype(f(a)) sum{};
  for (std::size_t p = 0; p < pieces; ++p) {
    const double mid = a + (static_cast<double>(p) + 0.5) * h;
    const double half = 0.5 * h;
    decltype(f(a)) piece{};
    for (std::size_t i = 0; i < kNodes.size(); ++i) {
      piece = piece + kWeights[i] * (f(mid - half * kNodes[i]) + f(mid + half * kNodes[i]));
    }
    sum = sum + half * piece;
  }
  return sum;
}

}  // namespace leanguard::road::quadrature
