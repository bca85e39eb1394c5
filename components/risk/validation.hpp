#pragma once
// What the risk model accepts (internal header). Beyond finiteness, the bounds reject values no
// riding motorcycle produces, so that a corrupt sample is reported instead of assessed.

#include <cmath>

#include "components/risk/risk.hpp"

namespace leanguard::risk::detail {

inline constexpr double kMaxSpeed_mps = 120.0;
inline constexpr double kMaxAcceleration_mps2 = 30.0;  // about 3 g
inline constexpr double kMaxCurvature_1pm = 1.0;       // 1 m radius
inline constexpr double kMaxCurvatureRate_1pm2 = 10.0;
inline constexpr double kMaxChestLean_rad = 1.0;  // 57 deg relative to the vehicle
inline constexpr double kMaxChestRate_radps = 20.0;
inline constexpr double kMaxBank_rad = 0.6;  // 34 deg: steeper than any road or banked track
inline constexpr double kMaxMu = 3.0;
inline constexpr double kMaxRoll_rad = 1.5707963267948966;

inline bool within(double x, double bound) {
  return std::isfinite(x) && std::abs(x) <= bound;
}
inline bool valid_mu(double mu) {
  return std::isfinite(mu) && mu > 0.0 && mu <= kMaxMu;
}

inline bool is_valid(const OperatingPoint& p) {
  return std::isfinite(p.speed_mps) && p.speed_mps >= 0.0 && p.speed_mps <= kMaxSpeed_mps &&
         within(p.longitudinal_acceleration_mps2, kMaxAcceleration_mps2) &&
         within(p.curvature_1pm, kMaxCurvature_1pm) &&
         within(p.dcurvature_ds_1pm2, kMaxCurvatureRate_1pm2) &&
         within(p.chest_lean_rad, kMaxChestLean_rad) &&
         within(p.chest_lean_rate_radps, kMaxChestRate_radps) && within(p.bank_rad, kMaxBank_rad) &&
         valid_mu(p.mu_x_max) && valid_mu(p.mu_y_max) && within(p.measured_roll_rad, kMaxRoll_rad);
}

inline bool is_valid(const AssessmentOptions& o) {
  return std::isfinite(o.front_brake_share) && o.front_brake_share >= 0.0 &&
         o.front_brake_share <= 1.0 && std::isfinite(o.utilization_target) &&
         o.utilization_target > 0.0 && o.utilization_target <= 10.0;
}

inline bool is_valid(const HorizonPoint& h) {
  return std::isfinite(h.s_m) && within(h.curvature_1pm, kMaxCurvature_1pm) &&
         within(h.dcurvature_ds_1pm2, kMaxCurvatureRate_1pm2) && within(h.bank_rad, kMaxBank_rad) &&
         valid_mu(h.mu_x) && valid_mu(h.mu_y) && std::isfinite(h.speed_limit_mps) &&
         h.speed_limit_mps >= 0.0;
}

inline bool is_valid(const PreviewState& s) {
  return std::isfinite(s.s_m) && std::isfinite(s.speed_mps) && s.speed_mps >= 0.0 &&
         s.speed_mps <= kMaxSpeed_mps &&
         within(s.longitudinal_acceleration_mps2, kMaxAcceleration_mps2) &&
         within(s.chest_lean_rad, kMaxChestLean_rad);
}

}  // namespace leanguard::risk::detail
