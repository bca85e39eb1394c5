#pragma once
// The one set of bounds a bus sample is checked against (docs/system.md, "Configuration and bad
// input"): magnitudes no powered two-wheeler, map or risk answer produces. A sample beyond them
// comes from a broken producer or a corrupted sample and is dropped whole, never processed. The
// field tables (components/fields/*.hpp) name these bounds in their checks, so every node that
// reads a type accepts exactly the same samples of it (a state road_map accepts is accepted by
// risk_estimator). Values within them but outside a model's domain are for the model to report
// (risk_estimator: Status::kInvalidInput). A recommended speed is checked against
// max_abs_speed_mps: the risk estimator reports "no limit found" as its 120 m/s search bound,
// which is advice, not bad input.

#include <cstddef>

namespace leanguard::fields {

struct ValidationLimits {
  double max_abs_position_m = 1.0e7;  // map frame coordinates (10 000 km)
  double max_abs_yaw_rad = 1.0e4;     // estimators may unwrap yaw; this is > 1500 turns
  double max_abs_speed_mps = 150.0;   // 540 km/h
  double max_abs_lateral_speed_mps = 50.0;
  double max_abs_yaw_rate_radps = 20.0;
  double max_abs_accel_mps2 = 100.0;  // ~10 g, beyond any tyre force
  double max_abs_roll_rad = 3.141592653589793;
  double max_abs_roll_rate_radps = 50.0;
  double max_abs_chest_lean_rad = 3.141592653589793;
  double max_abs_chest_lean_rate_radps = 50.0;
  double max_abs_steer_rad = 1.5707963267948966;
  double max_abs_s_m = 1.0e8;            // 100 000 km of road
  double max_abs_curvature_1pm = 100.0;  // 1 cm radius
  double max_abs_dcurvature_1pm2 = 1.0e4;
  double max_abs_bank_rad = 1.5707963267948966;
  double max_abs_grade_rad = 1.5707963267948966;
  double max_mu = 10.0;  // >= 0; 0 is what an off-map answer carries
  double max_road_width_m = 1.0e3;
  double max_ds_m = 100.0;
  std::size_t max_horizon_samples = 1024;  // the IDL bound (HORIZON_MAX_SAMPLES)
  // The risk library caps utilization at 10 (a wheel without load); 100 leaves room.
  double max_utilization = 100.0;
  double max_distance_ahead_m = 1.0e7;  // an exceedance or binding point ahead
  double max_deceleration_mps2 = 1.0e4;
  // What a warning tells the rider (the plant applies it): distances and times of its advice,
  // and when its level began.
  double max_advice_distance_m = 1.0e6;
  double max_advice_time_s = 1.0e6;
  double max_sim_time_s = 1.0e7;
  // What an external rider may command (RiderCommand): beyond these a command is not physical or
  // not safe to ride.
  double max_steer_command_rad = 1.0;
  double max_accel_command_mps2 = 15.0;   // beyond any tyre's grip
  double max_chest_command_rad = 0.7854;  // 45 deg, the scenario profiles' bound
  double max_command_validity_s = 10.0;
};

inline constexpr ValidationLimits kLimits{};

}  // namespace leanguard::fields
