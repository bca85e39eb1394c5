#include "sim/model/tyre_force.hpp"

#include <algorithm>
#include <cmath>

namespace leanguard::model {

double linear_lateral_force(double normal_load_n, double slip_angle_rad, double roll_rad,
                            double cornering_stiffness_per_rad, double camber_stiffness_per_rad) {
  const double load_n = std::max(normal_load_n, 0.0);  // a lifted wheel carries no force
  return load_n *
         (cornering_stiffness_per_rad * slip_angle_rad - camber_stiffness_per_rad * roll_rad);
}

double lateral_capacity(double normal_load_n, double longitudinal_force_n,
                        const TyreAdhesion& adhesion) {
  const double longitudinal_limit_n = adhesion.mu_x * normal_load_n;
  if (!(normal_load_n > 0.0) || !(adhesion.mu_y > 0.0) || !(longitudinal_limit_n > 0.0)) {
    return 0.0;
  }
  const double ratio = longitudinal_force_n / longitudinal_limit_n;
  return adhesion.mu_y * normal_load_n * std::sqrt(std::max(0.0, 1.0 - ratio * ratio));
}

double saturate_lateral_force(double linear_force_n, double capacity_n) {
  if (!(capacity_n > 0.0)) return 0.0;
  const double x = std::abs(linear_force_n) / capacity_n;
  const double n = kSaturationExponent;
  // Two algebraically equal forms, each safe from overflow on its side of |x| = 1.
  const double y = x <= 1.0 ? x / std::pow(1.0 + std::pow(x, n), 1.0 / n)
                            : 1.0 / std::pow(1.0 + std::pow(x, -n), 1.0 / n);
  return std::copysign(y * capacity_n, linear_force_n);
}

double friction_utilization(double normal_load_n, double longitudinal_force_n,
                            double lateral_force_n, const TyreAdhesion& adhesion) {
  const double fx_limit_n = adhesion.mu_x * normal_load_n;
  const double fy_limit_n = adhesion.mu_y * normal_load_n;
  if (!(fx_limit_n > 0.0) || !(fy_limit_n > 0.0)) {
    return (longitudinal_force_n == 0.0 && lateral_force_n == 0.0) ? 0.0 : kMaxUtilization;
  }
  const double value = std::hypot(longitudinal_force_n / fx_limit_n, lateral_force_n / fy_limit_n);
  return std::min(value, kMaxUtilization);
}

}  // namespace leanguard::model
