#include "components/road_map/road_map_wire.hpp"

#include "components/wire/wire_fields.hpp"

namespace leanguard::road_map {
namespace {

// Provenance of every answer: the state's sequence number and writer incarnation, its publication
// stamp as our source stamp (with the simulation time the state itself carries), our own sim time
// alike.
void fill_header(const msg::VehicleState& state, msg::SampleHeader& header) {
  header.source_seq(state.header().source_seq());
  header.source_incarnation(state.header().source_incarnation());
  header.source_stamp(state.header().publish_stamp());
  header.source_stamp().sim_time_s(state.header().source_stamp().sim_time_s());
  header.publish_stamp().sim_time_s(state.header().source_stamp().sim_time_s());
}

}  // namespace

StateSample to_sample(const msg::VehicleState& s) {
  return wire::from_message<StateSample>(s);
}

void to_message(const PositionResult& p, const msg::VehicleState& state, msg::RoadPosition& out) {
  wire::to_message(static_cast<const fields::RoadPosition&>(p), out);
  fill_header(state, out.header());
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
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = to_message(h.horizon.samples[i]);
}

msg::HorizonSample to_message(const road::HorizonSample& in) {
  msg::HorizonSample o;
  o.curvature_1pm(in.curvature_1pm);
  o.dcurvature_1pm2(in.dcurvature_ds_1pm2);
  o.bank_rad(in.bank_rad);
  o.grade_rad(in.grade_rad);
  o.mu_x_map(in.mu_x);
  o.mu_y_map(in.mu_y);
  o.speed_limit_mps(in.speed_limit_mps);
  o.road_width_m(in.width_m);
  return o;
}

}  // namespace leanguard::road_map
