#include "harness/plant/plant_core.hpp"

#include <algorithm>
#include <cmath>

namespace leanguard::plant {
namespace {

constexpr double kGravity_mps2 = 9.80665;

}  // namespace

std::string invalid_field(const WarningSample& w) {
  return fields::describe(fields::find_invalid(fields::kRiderWarningFields, w));
}

std::string invalid_field(const CommandSample& c) {
  return fields::describe(fields::find_invalid(fields::kRiderCommandFields, c));
}

rider::WarningAdvice rider_warning(const WarningSample& sample) {
  rider::WarningAdvice advice;
  advice.level = rider_level(static_cast<int>(sample.level));
  advice.has_recommendation = sample.has_recommendation;
  if (sample.has_recommendation) {
    advice.recommended_speed_mps = sample.recommended_speed_mps;
    advice.hazard_end_distance_m = sample.hazard_end_distance_m;
  }
  return advice;
}

rider::WarningLevel rider_level(int wire_level) {
  switch (wire_level) {
    case 1:
      return rider::WarningLevel::kLow;
    case 2:
      return rider::WarningLevel::kMedium;
    case 3:
      return rider::WarningLevel::kStrong;
    default:
      return rider::WarningLevel::kNone;
  }
}

ExternalRider::ExternalRider(model::VehicleParameters vehicle, rider::ChestControlParameters chest,
                             double front_brake_share, double max_steer_rad)
    : vehicle_(std::move(vehicle)),
      chest_(chest),
      front_brake_share_(front_brake_share),
      max_steer_rad_(max_steer_rad) {
  const auto& f = vehicle_.front_tyre;
  const auto& r = vehicle_.rear_tyre;
  // The wheels' spin inertia resists acceleration too: M + sum(i_w / R_w^2).
  effective_mass_kg_ = vehicle_.total_mass_kg() +
                       f.spin_inertia_kgm2 / (f.rolling_radius_m * f.rolling_radius_m) +
                       r.spin_inertia_kgm2 / (r.rolling_radius_m * r.rolling_radius_m);
}

void ExternalRider::accept(const CommandSample& command, double received_sim_time_s) {
  command_ = command;
  received_s_ = received_sim_time_s;
}

bool ExternalRider::fresh(double sim_time_s) const {
  return command_ && sim_time_s - received_s_ <= command_->valid_for_s;
}

model::DipInputs ExternalRider::apply(const model::DipInputs& inputs, const model::DipState& state,
                                      double sim_time_s) const {
  model::DipInputs out = inputs;
  if (!fresh(sim_time_s)) return out;
  const CommandSample& c = *command_;
  if (c.override_steer) out.steer_rad = std::clamp(c.steer_rad, -max_steer_rad_, max_steer_rad_);
  if (c.override_longitudinal) {
    const auto& res = vehicle_.resistance;
    const double m = vehicle_.total_mass_kg();
    const double u = state.speed_mps;
    const double resistance_n = 0.5 * res.air_density_kgpm3 * res.drag_area_m2 * u * std::abs(u) +
                                res.rolling_resistance_coeff * m * kGravity_mps2 *
                                    std::cos(inputs.bank_rad) * std::tanh(u / 0.5) +
                                m * kGravity_mps2 * std::sin(inputs.grade_rad);
    model::set_longitudinal_force(
        out, effective_mass_kg_ * c.longitudinal_accel_mps2 + resistance_n, front_brake_share_);
  }
  if (c.override_chest) {
    const double torque = -chest_.stiffness_nmprad * (state.chest_lean_rad - c.chest_lean_cmd_rad) -
                          chest_.damping_nmsprad * state.chest_lean_rate_radps;
    out.rider_torque_nm = std::clamp(torque, -chest_.max_torque_nm, chest_.max_torque_nm);
  }
  return out;
}

rider::IntegratorHold ExternalRider::held_channels(double sim_time_s) const {
  if (!fresh(sim_time_s)) return {};
  return {command_->override_longitudinal, command_->override_steer};
}

double DeadlineSchedule::lateness_us(long k, std::int64_t woke_ns) const {
  return static_cast<double>(std::max<std::int64_t>(0, woke_ns - deadline_ns(k))) * 1e-3;
}

}  // namespace leanguard::plant
