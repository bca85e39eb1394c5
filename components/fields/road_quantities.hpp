#pragma once
// The map's quantities at one s, which RoadPosition (at the vehicle) and RoadHorizon's samples
// (on the grid ahead) both carry under the same names: the struct and its rows, once.

#include <tuple>

#include "components/fields/field_table.hpp"
#include "components/fields/validation_limits.hpp"

namespace leanguard::fields {

// Curvature, its derivative, bank, grade, mapped adhesion, speed limit and width, in IDL order.
struct RoadQuantities {
  double curvature_1pm = 0.0;  // of the driving lane
  double dcurvature_1pm2 = 0.0;
  double bank_rad = 0.0;
  double grade_rad = 0.0;
  double mu_x_map = 0.0;
  double mu_y_map = 0.0;
  double speed_limit_mps = 0.0;  // 0: none mapped
  double road_width_m = 0.0;
};

inline constexpr auto kRoadQuantityFields = [] {
  using S = RoadQuantities;
  constexpr ValidationLimits l = kLimits;
  return std::tuple{
      field(
          "curvature_1pm", &S::curvature_1pm,
          [](auto& m) -> decltype(auto) { return m.curvature_1pm(); },
          magnitude(l.max_abs_curvature_1pm)),
      field(
          "dcurvature_1pm2", &S::dcurvature_1pm2,
          [](auto& m) -> decltype(auto) { return m.dcurvature_1pm2(); },
          magnitude(l.max_abs_dcurvature_1pm2)),
      field(
          "bank_rad", &S::bank_rad, [](auto& m) -> decltype(auto) { return m.bank_rad(); },
          magnitude(l.max_abs_bank_rad)),
      field(
          "grade_rad", &S::grade_rad, [](auto& m) -> decltype(auto) { return m.grade_rad(); },
          magnitude(l.max_abs_grade_rad)),
      field(
          "mu_x_map", &S::mu_x_map, [](auto& m) -> decltype(auto) { return m.mu_x_map(); },
          between(0.0, l.max_mu)),
      field(
          "mu_y_map", &S::mu_y_map, [](auto& m) -> decltype(auto) { return m.mu_y_map(); },
          between(0.0, l.max_mu)),
      field(
          "speed_limit_mps", &S::speed_limit_mps,
          [](auto& m) -> decltype(auto) { return m.speed_limit_mps(); },
          between(0.0, l.max_abs_speed_mps)),
      field(
          "road_width_m", &S::road_width_m,
          [](auto& m) -> decltype(auto) { return m.road_width_m(); },
          between(0.0, l.max_road_width_m)),
  };
}();

}  // namespace leanguard::fields
