#pragma once
// The tyre of docs/model.md section 4 as pure functions: slip, linear force with camber thrust,
// friction-ellipse capacity and its smooth saturation, utilization. Finite for every finite
// input (zero load, zero adhesion and lifted wheels included).

#include "sim/model/dip_inputs.hpp"

namespace leanguard::model {

// Exponent of the saturation x / (1 + |x|^n)^(1/n): within 1 % of linear below 60 % of the
// capacity (0.2 % at 0.6), never above it, C-infinity away from x = 0 and C1 (in fact C7) there.
inline constexpr double kSaturationExponent = 8.0;

// Largest utilization reported: a wheel without load has no friction ellipse.
inline constexpr double kMaxUtilization = 10.0;

// Fy_lin = Fz (k_alpha alpha - k_gamma phi); positive roll (leaning right) pushes right.
double linear_lateral_force(double normal_load_n, double slip_angle_rad, double roll_rad,
                            double cornering_stiffness_per_rad, double camber_stiffness_per_rad);

// cap = mu_y Fz sqrt(max(0, 1 - (Fx / (mu_x Fz))^2)); zero without load or adhesion.
double lateral_capacity(double normal_load_n, double longitudinal_force_n,
                        const TyreAdhesion& adhesion);

// Smooth saturation of linear_force_n to +-capacity_n (capacity <= 0 gives 0).
double saturate_lateral_force(double linear_force_n, double capacity_n);

// sqrt((Fx / (mu_x Fz))^2 + (Fy / (mu_y Fz))^2): 1 on the friction ellipse. Capped at
// kMaxUtilization; a force on an unloaded wheel reports the cap.
double friction_utilization(double normal_load_n, double longitudinal_force_n,
                            double lateral_force_n, const TyreAdhesion& adhesion);

}  // namespace leanguard::model
