#pragma once
// Parameters of the virtual rider (docs/model.md section 6), loaded from config/riders/*.yaml.
// docs/rider.md explains each loop and how the defaults were chosen.

#include <string>
#include <vector>

#include "components/common/config/yaml_reader.hpp"

namespace leanguard::rider {

// Warning levels as RiderWarning carries them (docs/model.md section 9).
enum class WarningLevel : int { kNone = 0, kLow = 1, kMedium = 2, kStrong = 3 };

// Countersteering roll loop. The gains are scheduled on speed from the wanted roll dynamics:
// with steer-to-lateral-acceleration u^2 / L and the roll balance B phi'' = A (g phi + a_y),
//   K_phi(u) = L (omega^2 B / A + g) / u^2,   K_phidot(u) = 2 zeta omega B L / (A u^2),
// i.e. both fall as 1 / u^2, which is the speed schedule of the paper's controller.
struct RollControlParameters {
  double natural_frequency_radps = 4.0;  // omega of the roll loop
  double damping_ratio = 0.8;            // zeta of the roll loop
  double min_schedule_speed_mps = 2.0;   // gains held below this (1/u^2 would explode)
  double max_steer_rad = 0.6;            // steer saturation
  // Optional corrections of the 1/u^2 law, multiplied onto K_phi and K_phidot and
  // interpolated linearly in speed (held beyond the ends); empty: 1. At high speed the lateral
  // dynamics (time constant M u / C_alpha) are slower than the roll loop and camber carries most
  // of the lateral force, so the kinematic law u^2 / L overstates the steer authority there.
  std::vector<double> schedule_speeds_mps;
  std::vector<double> roll_gain_scale;
  std::vector<double> roll_rate_gain_scale;
  // Lean schedule (docs/rider.md "Gain schedule"): K_phi and K_phidot times k(phi)^exponent,
  // k(phi) = B_c(phi) / (B_c(0) cos(phi)), B_c(phi) = B - A^2 cos^2(phi) / M the roll inertia
  // about the contact line with the lateral motion free. k is how much less the front tyre's
  // force rolls the leaned vehicle than the upright one (1 upright, 2.7 at 37 deg for the
  // sport tourer); 0: no lean schedule.
  double lean_roll_gain_exponent = 0.0;
  double lean_roll_rate_gain_exponent = 0.0;
};

// Path following: desired curvature from the preview curvature plus feedback on lateral
// offset and course error, turned into a desired roll.
struct PathControlParameters {
  double preview_time_s = 0.5;           // kappa_p is taken u * T_preview ahead
  // kappa_p is the mean curvature over a window of u * preview_window_s centred on the preview
  // point (0: the curvature at the point itself). A rider reads the bend ahead as a whole: the
  // lean is built up across the window instead of being asked for in one step.
  double preview_window_s = 0.0;
  double min_preview_distance_m = 1.0;   // at very low speed
  double natural_frequency_radps = 0.8;  // lateral-offset loop, well below the roll loop
  double damping_ratio = 0.9;
  double integral_rate_1ps = 0.2;      // integral action on the offset (0: none)
  double max_integral_offset_m = 1.0;  // anti-windup bound of integral_rate * integral(e_y)
  double max_roll_rad = 0.96;          // |phi_des| bound (55 deg)
  bool tyre_width_correction = true;   // docs/model.md section 7 tyre width and wheel spin terms
  bool chest_lean_correction = true;   // docs/model.md section 3 first-order chest lean effect
};

// PI speed control on the longitudinal acceleration, with a resistance and grade feedforward.
struct SpeedControlParameters {
  double proportional_gain_1ps = 0.8;  // m/s^2 per m/s of speed error
  double integral_gain_1ps2 = 0.1;     // m/s^2 per m of integrated speed error
  double max_acceleration_mps2 = 3.0;
  double max_deceleration_mps2 = 7.0;
  double front_brake_share = 0.7;  // share of braking force on the front wheel
  // Drive as a road rider gives it: at most this share of the rear tyre's grip as the rider
  // judges it (warning_reaction.lateral_limit_mps2 times the rear's static load, less the lean's
  // part on the rider's own ellipse), resistance included. 0: no limit but max_acceleration_mps2.
  double drive_grip_share = 0.0;
};

// Chest-lean PD: Mrider = -k_c (phi_r - phi_r_cmd) - c_c phi_r_dot.
struct ChestControlParameters {
  double stiffness_nmprad = 3000.0;
  double damping_nmsprad = 180.0;
  double max_torque_nm = 400.0;
};

// Reaction to a warning's advice (docs/rider.md "Reaction to warnings"): reaction_time_s after
// the onset of a warning at or above min_level that carries a recommended speed, the rider takes
// that speed as a cap on the speed target, brakes toward it at deceleration_mps2 scaled down by
// the lean (an ellipse in the rider's own terms: deceleration_mps2 upright, nothing left at
// lateral_limit_mps2, never less than closed_throttle_mps2), and holds the cap until the hazard's
// end is behind. A rider does not know the road's adhesion, so none of this uses it.
struct WarningReactionParameters {
  bool enabled = true;
  WarningLevel min_level = WarningLevel::kLow;
  double reaction_time_s = 1.0;
  double deceleration_mps2 = 4.0;      // chosen braking deceleration, upright
  double lateral_limit_mps2 = 7.85;    // the lateral acceleration the rider treats as full lean
  double closed_throttle_mps2 = 1.0;   // what is left when leaned that far: engine braking
  double capture_gain_1ps = 2.0;       // brake release as the speed nears the cap
  double min_speed_mps = 2.0;  // no braking below this (the rider does not stop on the road)
};

struct RiderParameters {
  std::string name = "default";
  RollControlParameters roll;
  PathControlParameters path;
  SpeedControlParameters speed;
  ChestControlParameters chest;
  WarningReactionParameters warning;
};

// Throws std::invalid_argument naming the field when a value is out of its range.
void require_valid(const RiderParameters& parameters);

// Schema-checked YAML: every key known, every value in range; config::ConfigError located at
// the offending key ("file:line:col: key: reason").
RiderParameters load_rider_parameters(const std::string& path);
RiderParameters read_rider_parameters(config::YamlMap& doc);

std::string level_name(WarningLevel level);

}  // namespace leanguard::rider
