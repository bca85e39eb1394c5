#pragma once
// The virtual rider of docs/model.md section 6, riding the TRUE road (road library):
//   steer   delta = L kappa_p - K_phi(u) (phi - phi_des) - K_phidot(u) phi_dot   (countersteer)
//   phi_des = -lean(kappa_cmd u^2) - phi_d - chest correction,
//             kappa_cmd = kappa_p - (w^2 e_y + w_i w^2 int(e_y) + 2 zeta w u e_chi) / u^2
//   speed   PI on the acceleration to the scenario's speed profile, limits, feedforward of
//           drag, rolling resistance and grade; brake/drive split into the two tyre forces
//   chest   Mrider = -k_c (phi_r - phi_r_cmd) - c_c phi_r_dot
//   warning reaction_time_s after the onset of advice at or above min_level: the recommended
//           speed caps the speed target, braking toward it is limited by the lean, the cap
//           holds until the hazard's end is behind (odometer), then the profile resumes.
// The laws are pure functions of (time, plant state, lane position, rider state); the class
// also offers a sampled, stateful use (step / advance) for the batch runner and the plant node.
// docs/rider.md has the derivation of the gain schedule and the tuning.

#include <memory>
#include <optional>

#include "components/road/road.hpp"
#include "components/vehicle/vehicle_parameters.hpp"
#include "sim/model/dip_inputs.hpp"
#include "sim/model/dip_state.hpp"
#include "sim/rider/lane_tracking.hpp"
#include "sim/rider/profile.hpp"
#include "sim/rider/rider_parameters.hpp"

namespace leanguard::rider {

// The rider's own continuous states (integrators).
struct RiderState {
  double speed_error_integral_m = 0.0;  // integral of (u_ref - u) dt
  double offset_integral_ms = 0.0;      // integral of e_y dt
  static constexpr int kSize = 2;
};

struct RiderCommand {
  double steer_rad = 0.0;
  double front_longitudinal_force_n = 0.0;
  double rear_longitudinal_force_n = 0.0;
  double rider_torque_nm = 0.0;
  // What the rider aimed at (traces, tests).
  double desired_roll_rad = 0.0;
  double preview_curvature_1pm = 0.0;
  double commanded_curvature_1pm = 0.0;
  double target_speed_mps = 0.0;
  double acceleration_command_mps2 = 0.0;
  double chest_lean_target_rad = 0.0;
  bool capped = false;               // a warning's recommended speed caps the target
  bool braking_for_warning = false;  // above the cap: braking toward it (speed integrator frozen)
  bool acceleration_limited = false;  // the acceleration command hit a limit (anti-windup)
};

// A RiderWarning as the rider takes it in: the level and the advice it carries.
struct WarningAdvice {
  WarningLevel level = WarningLevel::kNone;
  bool has_recommendation = false;     // false: no advice (the speed and distance are ignored)
  double recommended_speed_mps = 0.0;  // the hazard's safe speed
  double hazard_end_distance_m = 0.0;  // from the vehicle to the hazard's end, at the warning
};

// The speed cap a reacting rider holds (command() input).
struct SpeedCap {
  bool active = false;
  double speed_mps = 0.0;
};

// Which integrators advance() leaves unchanged (see VirtualRider::hold_integrators).
struct IntegratorHold {
  bool speed = false;  // the longitudinal channel was overridden
  bool path = false;   // the steer channel was overridden
};

class VirtualRider {
 public:
  // Throws std::invalid_argument for invalid rider parameters or a null road.
  // `true_adhesion`: where the plant's grip differs from the road file's (plant_inputs only;
  // the rider's laws never use adhesion).
  VirtualRider(model::VehicleParameters vehicle, RiderParameters parameters,
               std::shared_ptr<const road::Road> road, Profile speed_profile_mps,
               Profile chest_lean_profile_rad = Profile(0.0), TrueAdhesion true_adhesion = {});

  // ---- pure laws ----
  RiderCommand command(double t_s, const model::DipState& state, const LanePosition& lane,
                       const RiderState& rider_state, const SpeedCap& cap = {}) const;
  // The deceleration the rider brakes toward a cap with at the lean of `state`: the chosen
  // deceleration on the rider's own ellipse, a = a_c sqrt(1 - (a_y / a_y,limit)^2), a_y the
  // lateral acceleration the roll holds, floored at the closed-throttle deceleration.
  double warned_deceleration(const model::DipState& state) const;
  // The highest acceleration command the rider gives at the lean of `state` with resistance_n
  // to overcome (SpeedControlParameters::drive_grip_share), in [0.2, max_acceleration_mps2].
  double drive_limit_mps2(const model::DipState& state, double resistance_n) const;
  // Time derivative of the rider's integrators under `command` (conditional integration).
  RiderState state_rate(const model::DipState& state, const LanePosition& lane,
                        const RiderCommand& command, const RiderState& rider_state) const;
  // Roll loop alone: the steer for a wanted roll (roll-step tests use it without the path),
  // around a feedforward steer (steady_steer of the turn the rider expects); the gains are
  // K_phi(u) and K_phidot(u) on the lean schedule at roll_rad (lean_factor).
  double roll_steer(double speed_mps, double roll_rad, double roll_rate_radps,
                    double desired_roll_rad, double feedforward_steer_rad) const;
  // Steer that holds a steady turn at lateral acceleration a_y (= u^2 kappa) and roll roll_rad
  // (from the road normal) on a road banked bank_rad: kinematic L kappa plus the slip angles
  // the linear tyres need beside their camber force (docs/model.md section 4).
  double steady_steer(double speed_mps, double lateral_acceleration_mps2, double roll_rad,
                      double bank_rad) const;
  // Inverse of steady_roll on a flat road: the lateral acceleration a roll holds.
  double lateral_acceleration_for_roll(double roll_rad, double chest_lean_rad) const;
  // Chest-lean PD torque toward target_rad, clamped to the rider's strength (the chest alone is
  // an inverted pendulum on the main body: about +5.6 1/s unstable without it).
  double chest_torque(double chest_lean_rad, double chest_lean_rate_radps, double target_rad) const;
  double roll_gain(double speed_mps) const;       // K_phi(u), rad of steer per rad of roll
  double roll_rate_gain(double speed_mps) const;  // K_phidot(u), rad per rad/s
  // k(phi) = B_c(phi) / (B_c(0) cos(phi)), B_c(phi) = B - A^2 cos^2(phi) / M: the roll inertia
  // about the contact line with the lateral motion free, over the roll moment a lateral force
  // at the contact has (A cos(phi) / M per N), relative to upright. roll_steer scales K_phi by
  // k^lean_roll_gain_exponent and K_phidot by k^lean_roll_rate_gain_exponent (docs/rider.md
  // "Gain schedule"). Even in the roll (from the road normal), 1 upright; |roll| is held at
  // path_control.max_roll beyond it.
  double lean_factor(double roll_rad) const;
  // Roll (from the road normal, bank excluded) that holds lateral acceleration a_y with chest
  // lean chest_lean_rad, per the rider's corrections (docs/model.md sections 3 and 7).
  double steady_roll(double lateral_acceleration_mps2, double chest_lean_rad) const;
  // Plant inputs: the road's (bank, grade, true adhesion at the contacts) plus the command.
  model::DipInputs plant_inputs(const RiderCommand& command, const LanePosition& lane) const;

  // ---- sampled, stateful use ----
  // Locates the vehicle (tracking s from the previous sample), computes the command for time
  // t_s and returns the full plant inputs to hold until the next sample.
  model::DipInputs step(double t_s, const model::DipState& state);
  // Advances the integrators over the hold interval just ridden (forward Euler on the rates
  // of the last step, the same discretization a sampled controller has).
  void advance(double dt_s);
  // Freezes integrators over the next advance() only: the channel they act on was driven by
  // someone else (an external rider), so integrating the virtual rider's error there would
  // wind up and kick when control comes back (bumpless transfer).
  void hold_integrators(const IntegratorHold& hold) { hold_ = hold; }
  // A RiderWarning at time t_s (the current sample's). Advice at or above min_level starts the
  // reaction: reaction_time_s later (at the first step() from then on) its speed caps the
  // target until the odometer passes the hazard's end. Further advice before that takes the
  // lowest speed and the farthest end; once the cap holds, it tightens the cap and extends the
  // hold at once (the rider is already attending). A warning that drops or clears changes
  // nothing: a perceived warning is acted on, and a held cap is not given up early.
  void set_warning(const WarningAdvice& warning, double t_s);
  const SpeedCap& speed_cap() const { return cap_; }
  // Distance ridden since reset() (forward Euler on the sampled speed, as advance() runs).
  double odometer_m() const { return odometer_m_; }
  // Where the odometer must be for the cap to end (meaningful while the cap holds).
  double hold_end_odometer_m() const { return hold_end_m_; }
  // Position on the lane of a state, tracked from the last sample's s (no state change).
  LanePosition locate(const model::DipState& state) const;
  void reset(const RiderState& state, double s_guess_m);

  const RiderState& rider_state() const { return rider_state_; }
  const RiderCommand& last_command() const { return last_command_; }
  const LanePosition& last_lane() const { return last_lane_; }
  const RiderParameters& parameters() const { return parameters_; }
  const road::Road& road() const { return *road_; }
  const std::shared_ptr<const road::Road>& road_ptr() const { return road_; }
  const model::VehicleParameters& vehicle() const { return vehicle_; }
  const TrueAdhesion& true_adhesion() const { return true_adhesion_; }

 private:
  double scheduled_speed(double speed_mps) const;
  // Steer per lateral acceleration, rad / (m/s^2): kinematic L / u^2 at low speed, the front
  // tyre's immediate slip force (C_f delta / M) as the limit at high speed.
  double steer_compliance(double scheduled_speed_mps) const;
  double resistance_feedforward_n(double speed_mps, double bank_rad, double grade_rad) const;


  model::VehicleParameters vehicle_;
  RiderParameters parameters_;
  std::shared_ptr<const road::Road> road_;
  Profile speed_profile_;
  Profile chest_profile_;
  TrueAdhesion true_adhesion_;
  // Vehicle constants the laws use (docs/model.md section 3 notation).
  double first_moment_kgm_ = 0.0;   // A = Mr h + Mc (hc + lc)
  double roll_inertia_kgm2_ = 0.0;  // B11
  double effective_mass_kg_ = 0.0;  // M plus the wheels' spin inertia / R_w^2
  double spin_ratio_ = 0.0;         // sum(i_w / R_w) / (M hG)
  double crown_radius_m_ = 0.0;     // static-load weighted t
  double cog_height_m_ = 0.0;       // hG upright
  double chest_ratio_ = 0.0;        // Mc lc / A
  double front_force_authority_mps2_ = 0.0;
  double front_force_share_ = 0.0;  // (Fyf / Fzf) / (sum Fy / sum Fz), steady turn
  double rear_force_share_ = 0.0;   // C_f / M = k_alpha,f g Lr / L, per rad of steer
  // B_c(0) = B11 - A^2 / M, the upright roll inertia about the contact line (lean_factor).
  double upright_contact_roll_inertia_kgm2_ = 0.0;

  RiderState rider_state_;
  IntegratorHold hold_;
  double s_guess_m_ = 0.0;
  RiderCommand last_command_;
  LanePosition last_lane_;
  model::DipState last_state_;
  // Warning reaction.
  double odometer_m_ = 0.0;
  std::optional<double> reaction_onset_s_;  // advice perceived, not yet acted on
  double pending_cap_mps_ = 0.0;
  double pending_hold_end_m_ = 0.0;
  SpeedCap cap_;
  double hold_end_m_ = 0.0;
};

}  // namespace leanguard::rider
