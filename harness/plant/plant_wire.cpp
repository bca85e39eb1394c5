#include "harness/plant/plant_wire.hpp"

namespace leanguard::plant {
namespace {

void fill_tyre(const model::TyreOutputs& t, const model::TyreAdhesion& mu, msg::TyreTruth& out) {
  out.vertical_load_n(t.normal_load_n);
  out.lateral_force_n(t.lateral_force_n);
  out.longitudinal_force_n(t.longitudinal_force_n);
  out.slip_angle_rad(t.slip_angle_rad);
  out.mu_x_true(mu.mu_x);
  out.mu_y_true(mu.mu_y);
  out.utilization(t.utilization);
}

}  // namespace

msg::LossOfControl to_wire(const integrator::LossOfControlEvent& e) {
  switch (e.kind) {
    case integrator::LossOfControlKind::kLowside:
      return msg::LOC_CAPSIZE;
    case integrator::LossOfControlKind::kRoadDeparture:
      return msg::LOC_ROAD_DEPARTURE;
    case integrator::LossOfControlKind::kSlide:
      return e.cause == integrator::SlideCause::kFrontSaturated ? msg::LOC_SLIDE_FRONT
                                                                : msg::LOC_SLIDE_REAR;
  }
  return msg::LOC_NONE;
}

void to_state_message(const scenario::ScenarioStepper& s, std::uint32_t vehicle_id,
                      const msg::Stamp& stamp, msg::VehicleState& state) {
  const model::DipState& st = s.state();
  const model::DipInputs& in = s.inputs();
  const model::DipEvaluation e = s.evaluation();
  state.vehicle_id(vehicle_id);
  state.header().source_seq(static_cast<std::uint64_t>(s.index() + 1));
  state.header().source_stamp(stamp);  // a state is its own source
  state.header().source_stamp().sim_time_s(s.time_s());
  state.header().publish_stamp().sim_time_s(s.time_s());
  state.x_m(st.x_m);
  state.y_m(st.y_m);
  state.yaw_rad(st.yaw_rad);
  state.speed_mps(st.speed_mps);
  state.lateral_speed_mps(st.lateral_speed_mps);
  state.yaw_rate_radps(st.yaw_rate_radps);
  state.ax_mps2(e.longitudinal_acceleration_mps2);
  state.ay_mps2(e.lateral_acceleration_mps2);
  state.roll_rad(st.roll_rad);
  state.roll_rate_radps(st.roll_rate_radps);
  state.chest_lean_rad(st.chest_lean_rad);
  state.chest_lean_rate_radps(st.chest_lean_rate_radps);
  state.steer_rad(in.steer_rad);
}

void to_truth_message(const scenario::ScenarioStepper& s, std::uint32_t vehicle_id,
                      const msg::Stamp& stamp, msg::PlantTruth& truth) {
  const model::DipInputs& in = s.inputs();
  const model::DipEvaluation e = s.evaluation();
  truth.vehicle_id(vehicle_id);
  truth.header().source_seq(static_cast<std::uint64_t>(s.index() + 1));
  truth.header().source_stamp(stamp);
  truth.header().source_stamp().sim_time_s(s.time_s());
  truth.header().publish_stamp().sim_time_s(s.time_s());
  fill_tyre(e.front, in.front_adhesion, truth.front());
  fill_tyre(e.rear, in.rear_adhesion, truth.rear());
  if (const auto& first = s.first_event()) {
    truth.first_event(to_wire(*first));
    truth.first_event_time_s(first->time_s);
  } else {
    truth.first_event(msg::LOC_NONE);
    truth.first_event_time_s(0.0);
  }
}

WarningSample to_sample(const msg::RiderWarning& w) {
  WarningSample s;
  s.vehicle_id = w.vehicle_id();
  s.seq = w.header().source_seq();
  s.level = static_cast<int>(w.level());
  s.recommended_speed_mps = w.recommended_speed_mps();
  s.binding_distance_m = w.binding_distance_m();
  s.time_to_binding_s = w.time_to_binding_s();
  s.level_since_s = w.level_since_s();
  s.has_recommendation = w.has_recommendation();
  s.hazard_end_distance_m = w.hazard_end_distance_m();
  return s;
}

CommandSample to_sample(const msg::RiderCommand& c) {
  CommandSample s;
  s.vehicle_id = c.vehicle_id();
  s.override_steer = c.override_steer();
  s.override_longitudinal = c.override_longitudinal();
  s.override_chest = c.override_chest();
  s.steer_rad = c.steer_rad();
  s.longitudinal_accel_mps2 = c.longitudinal_accel_mps2();
  s.chest_lean_cmd_rad = c.chest_lean_cmd_rad();
  s.valid_for_s = c.valid_for_s();
  return s;
}

}  // namespace leanguard::plant
