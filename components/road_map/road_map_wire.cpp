#include "components/road_map/road_map_wire.hpp"

namespace leanguard::road_map {
namespace {

// Provenance of every answer: the state's sequence number, its publication stamp as our
// source stamp (with the simulation time the state itself carries), our own sim time alike.
void fill_header(const msg::VehicleState& state, msg::SampleHeader& header) {
  header.source_seq(state.header().source_seq());
  header.source_stamp(state.header().publish_stamp());
  header.source_stamp().sim_time_s(state.header().source_stamp().sim_time_s());
  header.publish_stamp().sim_time_s(state.header().source_stamp().sim_time_s());
}

}  // namespace

StateSample to_sample(const msg::VehicleState& s) {
  StateSample out;
  out.vehicle_id = s.vehicle_id();
  out.seq = s.header().source_seq();
  out.sim_time_s = s.header().source_stamp().sim_time_s();
  out.x_m = s.x_m();
  out.y_m = s.y_m();
  out.yaw_rad = s.yaw_rad();
  out.speed_mps = s.speed_mps();
  out.lateral_speed_mps = s.lateral_speed_mps();
  out.yaw_rate_radps = s.yaw_rate_radps();
  out.ax_mps2 = s.ax_mps2();
  out.ay_mps2 = s.ay_mps2();
  out.roll_rad = s.roll_rad();
  out.roll_rate_radps = s.roll_rate_radps();
  out.chest_lean_rad = s.chest_lean_rad();
  out.chest_lean_rate_radps = s.chest_lean_rate_radps();
  out.steer_rad = s.steer_rad();
  return out;
}

void to_message(const PositionResult& p, const msg::VehicleState& state, msg::RoadPosition& out) {
  out.vehicle_id(p.vehicle_id);
  fill_header(state, out.header());
  out.status(p.on_map ? msg::MATCH_ON_MAP : msg::MATCH_OFF_MAP);
  out.s_m(p.s_m);
  out.lateral_offset_m(p.lateral_offset_m);
  out.heading_error_rad(p.heading_error_rad);
  out.curvature_1pm(p.curvature_1pm);
  out.dcurvature_1pm2(p.dcurvature_ds_1pm2);
  out.bank_rad(p.bank_rad);
  out.grade_rad(p.grade_rad);
  out.mu_x_map(p.mu_x);
  out.mu_y_map(p.mu_y);
  out.speed_limit_mps(p.speed_limit_mps);
  out.road_width_m(p.width_m);
  out.horizon_seq(p.horizon_seq);
}

void to_message(const HorizonResult& h, const msg::VehicleState& state, msg::RoadHorizon& out) {
  out.vehicle_id(h.vehicle_id);
  fill_header(state, out.header());
  out.horizon_seq(h.horizon_seq);
  out.first_index(h.horizon.first_index);
  out.ds_m(h.horizon.ds_m);
  out.road_length_m(h.road_length_m);
  auto& samples = out.samples();
  samples.resize(h.horizon.samples.size());  // keeps its capacity between horizons
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const road::HorizonSample& in = h.horizon.samples[i];
    msg::HorizonSample& o = samples[i];
    o.curvature_1pm(in.curvature_1pm);
    o.dcurvature_1pm2(in.dcurvature_ds_1pm2);
    o.bank_rad(in.bank_rad);
    o.grade_rad(in.grade_rad);
    o.mu_x_map(in.mu_x);
    o.mu_y_map(in.mu_y);
    o.speed_limit_mps(in.speed_limit_mps);
    o.road_width_m(in.width_m);
  }
}

}  // namespace leanguard::road_map
