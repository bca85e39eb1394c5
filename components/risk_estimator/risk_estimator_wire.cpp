#include "components/risk_estimator/risk_estimator_wire.hpp"

namespace leanguard::risk_estimator {
namespace {

Stamp to_stamp(const msg::Stamp& s) {
  return {s.sim_time_s(), s.monotonic_ns(), s.realtime_ns()};
}

msg::RiskStatus to_wire(Status s) {
  switch (s) {
    case Status::kOk:
      return msg::RISK_OK;
    case Status::kNoAdmissibleLean:
      return msg::RISK_NO_ADMISSIBLE_LEAN;
    case Status::kInvalidInput:
      break;
  }
  return msg::RISK_INVALID_INPUT;
}

msg::HorizonStatus to_wire(HorizonStatus s) {
  switch (s) {
    case HorizonStatus::kOk:
      return msg::HORIZON_OK;
    case HorizonStatus::kMissing:
      break;
    case HorizonStatus::kStale:
      return msg::HORIZON_STALE;
    case HorizonStatus::kShort:
      return msg::HORIZON_SHORT;
  }
  return msg::HORIZON_MISSING;
}

}  // namespace

StateSample to_sample(const msg::VehicleState& s) {
  StateSample out;
  out.vehicle_id = s.vehicle_id();
  out.seq = s.header().source_seq();
  // The state's publication stamp, with the simulation time the state itself carries (as the
  // road_map node stamps its answers).
  out.source_stamp = to_stamp(s.header().publish_stamp());
  out.source_stamp.sim_time_s = s.header().source_stamp().sim_time_s();
  out.speed_mps = s.speed_mps();
  out.ax_mps2 = s.ax_mps2();
  out.roll_rad = s.roll_rad();
  out.chest_lean_rad = s.chest_lean_rad();
  out.chest_lean_rate_radps = s.chest_lean_rate_radps();
  out.lateral_speed_mps = s.lateral_speed_mps();
  out.yaw_rate_radps = s.yaw_rate_radps();
  out.ay_mps2 = s.ay_mps2();
  out.roll_rate_radps = s.roll_rate_radps();
  return out;
}

PositionSample to_sample(const msg::RoadPosition& p) {
  PositionSample out;
  out.vehicle_id = p.vehicle_id();
  out.seq = p.header().source_seq();
  switch (p.status()) {
    case msg::MATCH_ON_MAP:
      out.status = MatchStatus::kOnMap;
      break;
    case msg::MATCH_OFF_MAP:
      out.status = MatchStatus::kOffMap;
      break;
    default:
      out.status = MatchStatus::kNotInitialized;
      break;
  }
  out.s_m = p.s_m();
  out.curvature_1pm = p.curvature_1pm();
  out.dcurvature_ds_1pm2 = p.dcurvature_1pm2();
  out.bank_rad = p.bank_rad();
  out.mu_x_map = p.mu_x_map();
  out.mu_y_map = p.mu_y_map();
  out.horizon_seq = p.horizon_seq();
  return out;
}

void to_input(const msg::RoadHorizon& h, HorizonInput& out) {
  out.vehicle_id = h.vehicle_id();
  out.horizon_seq = h.horizon_seq();
  out.first_index = h.first_index();
  out.ds_m = h.ds_m();
  out.road_length_m = h.road_length_m();
  out.samples.resize(h.samples().size());
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    const msg::HorizonSample& in = h.samples()[i];
    out.samples[i] = {in.curvature_1pm(), in.dcurvature_1pm2(), in.bank_rad(),
                      in.mu_x_map(),      in.mu_y_map(),        in.speed_limit_mps()};
  }
}

void to_message(const Assessment& a, msg::RiskAssessment& out) {
  out.vehicle_id(a.vehicle_id);
  auto& header = out.header();
  header.source_seq(a.seq);
  header.source_stamp().sim_time_s(a.source_stamp.sim_time_s);
  header.source_stamp().monotonic_ns(a.source_stamp.monotonic_ns);
  header.source_stamp().realtime_ns(a.source_stamp.realtime_ns);
  header.publish_stamp().sim_time_s(a.source_stamp.sim_time_s);
  out.status(to_wire(a.status));
  out.horizon_status(to_wire(a.horizon_status));
  out.mu_x_map(a.mu_x_map);
  out.mu_y_map(a.mu_y_map);
  out.phi_equ_rad(a.phi_equ_rad);
  out.phi_min_rad(a.phi_min_rad);
  out.phi_max_rad(a.phi_max_rad);
  out.util_equ_front(a.util_equ_front);
  out.util_equ_rear(a.util_equ_rear);
  out.util_now_front(a.util_now_front);
  out.util_now_rear(a.util_now_rear);
  out.margin_rad(a.margin_rad);
  out.exceedance_ahead(a.exceedance_ahead);
  out.exceed_distance_m(a.exceed_distance_m);
  out.exceed_time_s(a.exceed_time_s);
  out.peak_util(a.peak_util);
  out.peak_distance_m(a.peak_distance_m);
  out.safe_speed_mps(a.safe_speed_mps);
  out.required_decel_mps2(a.required_decel_mps2);
  out.s_m(a.s_m);
  out.speed_mps(a.speed_mps);
  out.hazard_ahead(a.hazard_ahead);
  out.hazard_start_s_m(a.hazard_start_s_m);
  out.hazard_end_s_m(a.hazard_end_s_m);
  out.hazard_binding_s_m(a.hazard_binding_s_m);
  out.hazard_safe_speed_mps(a.hazard_safe_speed_mps);
  out.envelope_low_mps(a.envelope_low_mps);
  out.envelope_medium_mps(a.envelope_medium_mps);
  out.envelope_strong_mps(a.envelope_strong_mps);
  out.hazard_required_decel_mps2(a.hazard_required_decel_mps2);
  out.ax_mps2(a.ax_mps2);
}

}  // namespace leanguard::risk_estimator
