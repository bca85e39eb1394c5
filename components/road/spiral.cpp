// Clothoid: heading is the quadratic k0 s + c s^2 / 2, position its cos/sin integral.
#include <algorithm>
#include <cmath>

#include "components/road/gauss_legendre.hpp"
#include "components/road/geometry_eval.hpp"

namespace leanguard::road::detail {
namespace {
// Heading change per quadrature piece. With 10 Gauss points the truncation error of one piece
// is of order (0.25)^20 / 20!, far below rounding, so the result is exact to ~1e-15 relative.
constexpr double kMaxTurnPerPiece_rad = 0.25;
}  // namespace

CurvePoint evaluate_spiral_local(const SpiralGeometry& g, double length_m, double s_m) {
  const double sharpness = (g.curvature_end_1pm - g.curvature_start_1pm) / length_m;
  const double k0 = g.curvature_start_1pm;
  const double ks = k0 + sharpness * s_m;
  // |curvature| is linear in s, so its maximum over [0, s] sits at an end.
  const double turn_bound = std::max(std::abs(k0), std::abs(ks)) * s_m;
  const auto pieces =
      static_cast<std::size_t>(std::max(1.0, std::ceil(turn_bound / kMaxTurnPerPiece_rad)));
  const auto heading = [&](double u) { return u * (k0 + 0.5 * sharpness * u); };
  const quadrature::Vec2 p = quadrature::integrate(
      [&](double u) {
        const double h = heading(u);
        return quadrature::Vec2{std::cos(h), std::sin(h)};
      },
      0.0, s_m, pieces);
  return {p.x, p.y, heading(s_m), ks, sharpness};
}

}  // namespace leanguard::road::detail
