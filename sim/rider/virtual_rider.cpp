#include "sim/rider/virtual_rider.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "sim/model/dip_model.hpp"

namespace leanguard::rider {
namespace {

constexpr double kG = model::kGravity_mps2;
// The drive limit's floor (VirtualRider::drive_limit_mps2).
constexpr double kMinDrive_mps2 = 0.2;
// Below this window the preview is the curvature at the preview point.
constexpr double kMinWindow_m = 0.05;

double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (xs.empty()) return 1.0;
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  std::size_t i = 1;
  while (xs[i] < x) ++i;
  return ys[i - 1] + (ys[i] - ys[i - 1]) * (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
}

}  // namespace

VirtualRider::VirtualRider(model::VehicleParameters vehicle, RiderParameters parameters,
                           std::shared_ptr<const road::Road> road, Profile speed_profile_mps,
                           Profile chest_lean_profile_rad, TrueAdhesion true_adhesion)
    : vehicle_(std::move(vehicle)),
      parameters_(std::move(parameters)),
      road_(std::move(road)),
      speed_profile_(std::move(speed_profile_mps)),
      chest_profile_(std::move(chest_lean_profile_rad)),
      true_adhesion_(std::move(true_adhesion)) {
  if (!road_) throw std::invalid_argument("VirtualRider needs a road");
  require_valid(parameters_);
  model::require_valid(vehicle_);
  const auto& p = vehicle_;
  const double mr = p.main_body.mass_kg, mc = p.chest.mass_kg, h = p.main_body.cog_height_m;
  const double hc = p.chest.joint_height_m, lc = p.chest.cog_above_joint_m;
  first_moment_kgm_ = mr * h + mc * (hc + lc);
  roll_inertia_kgm2_ = p.main_body.inertia.xx_kgm2 + p.chest.inertia.xx_kgm2 + mr * h * h +
                       mc * (hc + lc) * (hc + lc);
  const auto& f = p.front_tyre;
  const auto& r = p.rear_tyre;
  effective_mass_kg_ = p.total_mass_kg() +
                       f.spin_inertia_kgm2 / (f.rolling_radius_m * f.rolling_radius_m) +
                       r.spin_inertia_kgm2 / (r.rolling_radius_m * r.rolling_radius_m);
  cog_height_m_ = p.upright_cog_height_m();
  spin_ratio_ =
      (f.spin_inertia_kgm2 / f.rolling_radius_m + r.spin_inertia_kgm2 / r.rolling_radius_m) /
      (p.total_mass_kg() * cog_height_m_);
  // Static loads are Lr / L on the front and Lf / L on the rear.
  crown_radius_m_ =
      (f.crown_radius_m * p.rear_contact_behind_m + r.crown_radius_m * p.front_contact_ahead_m) /
      p.wheelbase_m();
  chest_ratio_ = mc * lc / first_moment_kgm_;
  // Positive for every vehicle: A^2 / M <= sum m h^2 (Cauchy-Schwarz), so B_c(0) >= sum I_xx.
  upright_contact_roll_inertia_kgm2_ =
      roll_inertia_kgm2_ - first_moment_kgm_ * first_moment_kgm_ / p.total_mass_kg();
  // Fy / Fz of each tyre per unit of (total lateral force / total load) in a steady turn.
  const double lf = p.front_contact_ahead_m, lr = p.rear_contact_behind_m;
  const double tpf = f.pneumatic_trail_m, tpr = r.pneumatic_trail_m;
  front_force_share_ = (lr + tpr) / (lf + lr + tpr - tpf) * p.wheelbase_m() / lr;
  rear_force_share_ = (lf - tpf) / (lf + lr + tpr - tpf) * p.wheelbase_m() / lf;
  front_force_authority_mps2_ =
      f.cornering_stiffness_per_rad * kG * p.rear_contact_behind_m / p.wheelbase_m();
}

double VirtualRider::scheduled_speed(double speed_mps) const {
  return std::max(std::abs(speed_mps), parameters_.roll.min_schedule_speed_mps);
}

double VirtualRider::steer_compliance(double u) const {
  return vehicle_.wheelbase_m() / (u * u) + 1.0 / front_force_authority_mps2_;
}

double VirtualRider::roll_gain(double speed_mps) const {
  const double u = scheduled_speed(speed_mps);
  const double w = parameters_.roll.natural_frequency_radps;
  const RollControlParameters& r = parameters_.roll;
  return interpolate(r.schedule_speeds_mps, r.roll_gain_scale, u) *
         (w * w * roll_inertia_kgm2_ / first_moment_kgm_ + kG) * steer_compliance(u);
}

double VirtualRider::roll_rate_gain(double speed_mps) const {
  const double u = scheduled_speed(speed_mps);
  const double w = parameters_.roll.natural_frequency_radps;
  const RollControlParameters& r = parameters_.roll;
  return interpolate(r.schedule_speeds_mps, r.roll_rate_gain_scale, u) * 2.0 * r.damping_ratio * w *
         roll_inertia_kgm2_ / first_moment_kgm_ * steer_compliance(u);
}

double VirtualRider::lean_factor(double roll_rad) const {
  const double c = std::cos(std::min(std::abs(roll_rad), parameters_.path.max_roll_rad));
  const double contact_roll_inertia_kgm2 =
      roll_inertia_kgm2_ - first_moment_kgm_ * first_moment_kgm_ * c * c / vehicle_.total_mass_kg();
  return contact_roll_inertia_kgm2 / (upright_contact_roll_inertia_kgm2_ * c);
}

double VirtualRider::roll_steer(double speed_mps, double roll_rad, double roll_rate_radps,
                                double desired_roll_rad, double feedforward_steer_rad) const {
  // The gains the upright design gives, carried to the lean: leaned, the same front-tyre force
  // rolls the vehicle k(phi) times less (a larger inertia about the contact line, a shorter arm),
  // while the tyres near their cap give less force per steer (docs/rider.md "Gain schedule").
  const RollControlParameters& r = parameters_.roll;
  const double k = lean_factor(roll_rad);
  const double steer =
      feedforward_steer_rad -
      roll_gain(speed_mps) * std::pow(k, r.lean_roll_gain_exponent) *
          (roll_rad - desired_roll_rad) -
      roll_rate_gain(speed_mps) * std::pow(k, r.lean_roll_rate_gain_exponent) * roll_rate_radps;
  return std::clamp(steer, -parameters_.roll.max_steer_rad, parameters_.roll.max_steer_rad);
}

double VirtualRider::chest_torque(double chest_lean_rad, double chest_lean_rate_radps,
                                  double target_rad) const {
  const ChestControlParameters& chest = parameters_.chest;
  const double torque = -chest.stiffness_nmprad * (chest_lean_rad - target_rad) -
                        chest.damping_nmsprad * chest_lean_rate_radps;
  return std::clamp(torque, -chest.max_torque_nm, chest.max_torque_nm);
}

double VirtualRider::steady_roll(double lateral_acceleration_mps2, double chest_lean_rad) const {
  const double ay = lateral_acceleration_mps2;
  double lean = 0.0;
  if (parameters_.path.tyre_width_correction) {
    // docs/model.md section 7: wheel spin scales the lean of the resultant, tyre width adds the
    // contact point's walk toward the lean.
    const double theta = std::atan(ay / kG * (1.0 + spin_ratio_));
    const double t = crown_radius_m_;
    lean = theta + std::asin(t * std::sin(theta) / (cog_height_m_ - t));
  } else {
    lean = std::atan(ay / kG);
  }
  double roll = -lean;  // left turn (a_y > 0) leans left: phi < 0
  if (parameters_.path.chest_lean_correction) roll -= chest_ratio_ * chest_lean_rad;
  return roll;
}

double VirtualRider::lateral_acceleration_for_roll(double roll_rad, double chest_lean_rad) const {
  double lean = -roll_rad;
  if (parameters_.path.chest_lean_correction) lean -= chest_ratio_ * chest_lean_rad;
  if (!parameters_.path.tyre_width_correction) return kG * std::tan(lean);
  // Inverse of steady_roll: the resultant runs from the CoG, hG - t above the crown centre
  // along the vehicle's plane, to the contact point, t below the crown centre.
  const double t = crown_radius_m_;
  const double theta =
      std::atan2((cog_height_m_ - t) * std::sin(lean), t + (cog_height_m_ - t) * std::cos(lean));
  return kG * std::tan(theta) / (1.0 + spin_ratio_);
}

double VirtualRider::steady_steer(double speed_mps, double lateral_acceleration_mps2,
                                  double roll_rad, double bank_rad) const {
  const double u = scheduled_speed(speed_mps);
  // Linear steady turn: yaw balance with the aligning moments splits the lateral force,
  // Fyf (Lf - tp_f) = Fyr (Lr + tp_r); each tyre's slip angle then supplies what camber
  // does not, Fy / Fz = k_alpha alpha - k_gamma phi; steer = L kappa + alpha_f - alpha_r.
  const double g_normal = kG * std::cos(bank_rad);
  const double demand = (lateral_acceleration_mps2 + kG * std::sin(bank_rad)) / g_normal;
  const double front_alpha =
      (front_force_share_ * demand + vehicle_.front_tyre.camber_stiffness_per_rad * roll_rad) /
      vehicle_.front_tyre.cornering_stiffness_per_rad;
  const double rear_alpha =
      (rear_force_share_ * demand + vehicle_.rear_tyre.camber_stiffness_per_rad * roll_rad) /
      vehicle_.rear_tyre.cornering_stiffness_per_rad;
  return vehicle_.wheelbase_m() * lateral_acceleration_mps2 / (u * u) + front_alpha - rear_alpha;
}

double VirtualRider::resistance_feedforward_n(double speed_mps, double bank_rad,
                                              double grade_rad) const {
  const auto& r = vehicle_.resistance;
  const double m = vehicle_.total_mass_kg();
  return 0.5 * r.air_density_kgpm3 * r.drag_area_m2 * speed_mps * std::abs(speed_mps) +
         r.rolling_resistance_coeff * m * kG * std::cos(bank_rad) * std::tanh(speed_mps / 0.5) +
         m * kG * std::sin(grade_rad);
}

double VirtualRider::warned_deceleration(const model::DipState& state) const {
  const WarningReactionParameters& wr = parameters_.warning;
  // The lean the rider feels, as the lateral acceleration that roll holds in a steady turn.
  const double ay = lateral_acceleration_for_roll(state.roll_rad, state.chest_lean_rad);
  const double used = std::min(1.0, std::abs(ay) / wr.lateral_limit_mps2);
  const double ellipse = wr.deceleration_mps2 * std::sqrt(1.0 - used * used);
  return std::max(ellipse, std::min(wr.closed_throttle_mps2, wr.deceleration_mps2));
}

double VirtualRider::drive_limit_mps2(const model::DipState& state, double resistance_n) const {
  const SpeedControlParameters& sp = parameters_.speed;
  if (sp.drive_grip_share <= 0.0) return sp.max_acceleration_mps2;
  const WarningReactionParameters& wr = parameters_.warning;
  const double ay = lateral_acceleration_for_roll(state.roll_rad, state.chest_lean_rad);
  const double used = std::min(1.0, std::abs(ay) / wr.lateral_limit_mps2);
  // The rear's static load times the rider's idea of full grip, shrunk by the lean.
  const double grip_n = sp.drive_grip_share * vehicle_.total_mass_kg() * wr.lateral_limit_mps2 *
                        vehicle_.front_contact_ahead_m / vehicle_.wheelbase_m() *
                        std::sqrt(1.0 - used * used);
  // Never below a touch of throttle: a rider can always add a little (and holding the speed,
  // which the resistance feedforward does, stays inside the limit rather than on it).
  return std::clamp((grip_n - resistance_n) / effective_mass_kg_, kMinDrive_mps2,
                    sp.max_acceleration_mps2);
}

RiderCommand VirtualRider::command(double t_s, const model::DipState& state,
                                   const LanePosition& lane, const RiderState& rider_state,
                                   const SpeedCap& cap) const {
  const PathControlParameters& path = parameters_.path;
  RiderCommand c;
  const double u = state.speed_mps;
  const double us = scheduled_speed(u);
  const double s = lane.s_m;
  const road::RoadSurface surface = surface_at(*road_, s);

  // Chest first: its target feeds the roll correction.
  c.chest_lean_target_rad = chest_profile_.value(t_s, s);
  c.rider_torque_nm =
      chest_torque(state.chest_lean_rad, state.chest_lean_rate_radps, c.chest_lean_target_rad);

  // Path: preview curvature plus second-order offset dynamics e_y'' + 2 zeta w e_y' + w^2 e_y
  // (+ integral), e_y' = u sin(course error), turned into a curvature demand.
  const double preview_m = std::max(u * path.preview_time_s, path.min_preview_distance_m);
  const double window_m = std::abs(u) * path.preview_window_s;
  if (window_m > kMinWindow_m) {
    // The mean curvature over the window is its heading change over its length (exact for any
    // segment type, steps included).
    const double near_m = s + preview_m - 0.5 * window_m;
    const double turn_rad = std::remainder(lane_point(*road_, near_m + window_m).heading_rad -
                                               lane_point(*road_, near_m).heading_rad,
                                           2.0 * std::acos(-1.0));
    c.preview_curvature_1pm = turn_rad / window_m;
  } else {
    c.preview_curvature_1pm = lane_point(*road_, s + preview_m).curvature_1pm;
  }
  const double course_error = lane.heading_error_rad + std::atan2(state.lateral_speed_mps, us);
  const double w = path.natural_frequency_radps;
  const double offset_rate = u * std::sin(course_error);
  const double feedback_mps2 = w * w * lane.lateral_offset_m +
                               path.integral_rate_1ps * w * w * rider_state.offset_integral_ms +
                               2.0 * path.damping_ratio * w * offset_rate;
  c.commanded_curvature_1pm = c.preview_curvature_1pm - feedback_mps2 / (us * us);
  // The roll (from the road normal) a steady turn at lateral acceleration ay asks for.
  const auto roll_for = [&](double ay) {
    return std::clamp(steady_roll(ay, c.chest_lean_target_rad) - surface.bank_rad,
                      -path.max_roll_rad, path.max_roll_rad);
  };
  c.desired_roll_rad = roll_for(c.commanded_curvature_1pm * u * u);
  // Steer feedforward: the steady steer of the preview turn at the roll that turn asks for.
  const double preview_ay = c.preview_curvature_1pm * u * u;
  c.steer_rad = roll_steer(u, state.roll_rad, state.roll_rate_radps, c.desired_roll_rad,
                           steady_steer(u, preview_ay, roll_for(preview_ay), surface.bank_rad));

  // Speed: PI to the profile, or to the cap when a warning's advice caps it.
  const SpeedControlParameters& sp = parameters_.speed;
  const WarningReactionParameters& wr = parameters_.warning;
  const double profile_speed = speed_profile_.value(t_s, s);
  const double cap_speed = std::max(cap.speed_mps, wr.min_speed_mps);
  c.capped = cap.active && cap_speed < profile_speed;
  c.target_speed_mps = c.capped ? cap_speed : profile_speed;
  const double error = c.target_speed_mps - u;
  double accel = (c.capped ? 0.0 : speed_profile_.rate(t_s, s, u)) +
                 sp.proportional_gain_1ps * error +
                 sp.integral_gain_1ps2 * rider_state.speed_error_integral_m;
  if (c.capped && error < 0.0) {
    // Above the cap: brake toward it at what the lean allows, easing off over the last
    // a / capture_gain of speed; the PI takes over at the cap with its integrator as it was.
    c.braking_for_warning = true;
    accel = std::max(std::min(accel, wr.capture_gain_1ps * error), -warned_deceleration(state));
  }
  const double resistance_n = resistance_feedforward_n(u, surface.bank_rad, surface.grade_rad);
  const double limited =
      std::clamp(accel, -sp.max_deceleration_mps2, drive_limit_mps2(state, resistance_n));
  c.acceleration_limited = limited != accel;
  c.acceleration_command_mps2 = limited;
  const double force = effective_mass_kg_ * limited + resistance_n;
  model::DipInputs split;
  model::set_longitudinal_force(split, force, sp.front_brake_share);
  c.front_longitudinal_force_n = split.front_longitudinal_force_n;
  c.rear_longitudinal_force_n = split.rear_longitudinal_force_n;
  return c;
}

RiderState VirtualRider::state_rate(const model::DipState& state, const LanePosition& lane,
                                    const RiderCommand& c, const RiderState& rider_state) const {
  RiderState rate;
  const double error = c.target_speed_mps - state.speed_mps;
  // Conditional integration: no integration while braking toward a cap, nor while the limit
  // is active and the error would push further into it.
  const bool into_limit =
      c.acceleration_limited && ((c.acceleration_command_mps2 > 0.0) == (error > 0.0));
  rate.speed_error_integral_m = (c.braking_for_warning || into_limit) ? 0.0 : error;
  const PathControlParameters& path = parameters_.path;
  const double bound =
      path.integral_rate_1ps > 0.0 ? path.max_integral_offset_m / path.integral_rate_1ps : 0.0;
  const bool saturated = std::abs(rider_state.offset_integral_ms) >= bound &&
                         (rider_state.offset_integral_ms > 0.0) == (lane.lateral_offset_m > 0.0);
  rate.offset_integral_ms =
      (path.integral_rate_1ps > 0.0 && !saturated) ? lane.lateral_offset_m : 0.0;
  return rate;
}

model::DipInputs VirtualRider::plant_inputs(const RiderCommand& c, const LanePosition& lane) const {
  model::DipInputs in = road_contact_inputs(*road_, vehicle_, lane.s_m, true_adhesion_);
  in.steer_rad = c.steer_rad;
  in.front_longitudinal_force_n = c.front_longitudinal_force_n;
  in.rear_longitudinal_force_n = c.rear_longitudinal_force_n;
  in.rider_torque_nm = c.rider_torque_nm;
  return in;
}

LanePosition VirtualRider::locate(const model::DipState& state) const {
  return locate_on_lane(*road_, state.x_m, state.y_m, state.yaw_rad, s_guess_m_);
}

model::DipInputs VirtualRider::step(double t_s, const model::DipState& state) {
  last_lane_ = locate(state);
  s_guess_m_ = last_lane_.s_m;
  last_state_ = state;
  if (reaction_onset_s_ && t_s - *reaction_onset_s_ >= parameters_.warning.reaction_time_s - 1e-9) {
    cap_.speed_mps = cap_.active ? std::min(cap_.speed_mps, pending_cap_mps_) : pending_cap_mps_;
    hold_end_m_ = cap_.active ? std::max(hold_end_m_, pending_hold_end_m_) : pending_hold_end_m_;
    cap_.active = true;
    reaction_onset_s_.reset();
  }
  if (cap_.active && odometer_m_ >= hold_end_m_) cap_ = {};
  last_command_ = command(t_s, state, last_lane_, rider_state_, cap_);
  return plant_inputs(last_command_, last_lane_);
}

void VirtualRider::advance(double dt_s) {
  const RiderState rate = state_rate(last_state_, last_lane_, last_command_, rider_state_);
  if (!hold_.speed) rider_state_.speed_error_integral_m += dt_s * rate.speed_error_integral_m;
  if (!hold_.path) rider_state_.offset_integral_ms += dt_s * rate.offset_integral_ms;
  hold_ = {};
  odometer_m_ += dt_s * last_state_.speed_mps;
  const PathControlParameters& path = parameters_.path;
  if (path.integral_rate_1ps > 0.0) {
    const double bound = path.max_integral_offset_m / path.integral_rate_1ps;
    rider_state_.offset_integral_ms = std::clamp(rider_state_.offset_integral_ms, -bound, bound);
  }
}

void VirtualRider::set_warning(const WarningAdvice& w, double t_s) {
  const WarningReactionParameters& wr = parameters_.warning;
  if (!wr.enabled || static_cast<int>(w.level) < static_cast<int>(wr.min_level) ||
      !w.has_recommendation || !std::isfinite(w.recommended_speed_mps) ||
      !std::isfinite(w.hazard_end_distance_m)) {
    return;
  }
  const double speed = std::max(w.recommended_speed_mps, 0.0);
  const double end_m = odometer_m_ + std::max(w.hazard_end_distance_m, 0.0);
  if (cap_.active) {
    cap_.speed_mps = std::min(cap_.speed_mps, speed);
    hold_end_m_ = std::max(hold_end_m_, end_m);
  } else if (reaction_onset_s_) {
    pending_cap_mps_ = std::min(pending_cap_mps_, speed);
    pending_hold_end_m_ = std::max(pending_hold_end_m_, end_m);
  } else {
    reaction_onset_s_ = t_s;
    pending_cap_mps_ = speed;
    pending_hold_end_m_ = end_m;
  }
}

void VirtualRider::reset(const RiderState& state, double s_guess_m) {
  rider_state_ = state;
  s_guess_m_ = s_guess_m;
  odometer_m_ = 0.0;
  reaction_onset_s_.reset();
  cap_ = {};
  hold_end_m_ = 0.0;
}

}  // namespace leanguard::rider
