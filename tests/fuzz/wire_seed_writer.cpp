// Writes the wire targets' seeds (tests/fuzz/corpus/wire_*): each type serialized as a DDS
// writer sends it, once with every field zero and once with a plausible sample (a vehicle at
// 15 m/s leaning 0.3 rad on a 60 m bend). Run it again when an IDL type changes:
//   build-sanitize/fuzz/wire_seed_writer tests/fuzz/corpus
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "leanguard_idl/RiderCommandPubSubTypes.h"
#include "leanguard_idl/RiderWarningPubSubTypes.h"
#include "leanguard_idl/RiskAssessmentPubSubTypes.h"
#include "leanguard_idl/RoadHorizonPubSubTypes.h"
#include "leanguard_idl/RoadPositionPubSubTypes.h"
#include "leanguard_idl/VehicleStatePubSubTypes.h"

namespace {

namespace fs = std::filesystem;
namespace msg = leanguard::msg;

template <class PubSubType, class Message>
void write(const fs::path& folder, const std::string& name, Message message) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  if (!type.serialize(&message, &payload)) {
    std::fprintf(stderr, "cannot serialize %s\n", name.c_str());
    std::exit(1);
  }
  fs::create_directories(folder);
  std::ofstream out(folder / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
}

void stamp(msg::SampleHeader& header, double sim_time_s) {
  header.source_seq(42);
  header.source_stamp().sim_time_s(sim_time_s);
  header.source_stamp().monotonic_ns(1'000'000'000);
  header.publish_stamp().sim_time_s(sim_time_s);
  header.publish_stamp().monotonic_ns(1'000'100'000);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const fs::path corpus = argv[1];
  const double t_s = 2.1;

  write<msg::VehicleStatePubSubType>(corpus / "wire_vehicle_state", "zero", msg::VehicleState{});
  msg::VehicleState state;
  state.vehicle_id(1);
  stamp(state.header(), t_s);
  state.x_m(120.0);
  state.y_m(-4.0);
  state.yaw_rad(0.4);
  state.speed_mps(15.0);
  state.yaw_rate_radps(0.25);
  state.roll_rad(0.3);
  state.steer_rad(0.01);
  write<msg::VehicleStatePubSubType>(corpus / "wire_vehicle_state", "riding", state);

  write<msg::RoadPositionPubSubType>(corpus / "wire_road_position", "zero", msg::RoadPosition{});
  msg::RoadPosition position;
  position.vehicle_id(1);
  stamp(position.header(), t_s);
  position.s_m(130.0);
  position.curvature_1pm(1.0 / 60.0);
  position.mu_x_map(1.0);
  position.mu_y_map(1.0);
  position.horizon_seq(7);
  write<msg::RoadPositionPubSubType>(corpus / "wire_road_position", "riding", position);

  write<msg::RoadHorizonPubSubType>(corpus / "wire_road_horizon", "zero", msg::RoadHorizon{});
  msg::RoadHorizon horizon;
  horizon.vehicle_id(1);
  stamp(horizon.header(), t_s);
  horizon.horizon_seq(7);
  horizon.first_index(130);
  horizon.ds_m(1.0);
  horizon.road_length_m(900.0);
  for (int i = 0; i < 8; ++i) {
    msg::HorizonSample sample;
    sample.curvature_1pm(i < 4 ? 0.0 : 1.0 / 60.0);
    sample.mu_x_map(1.0);
    sample.mu_y_map(1.0);
    sample.speed_limit_mps(25.0);
    sample.road_width_m(3.5);
    horizon.samples().push_back(sample);
  }
  write<msg::RoadHorizonPubSubType>(corpus / "wire_road_horizon", "riding", horizon);

  write<msg::RiskAssessmentPubSubType>(corpus / "wire_risk_assessment", "zero",
                                       msg::RiskAssessment{});
  msg::RiskAssessment assessment;
  assessment.vehicle_id(1);
  stamp(assessment.header(), t_s);
  write<msg::RiskAssessmentPubSubType>(corpus / "wire_risk_assessment", "riding", assessment);

  write<msg::RiderWarningPubSubType>(corpus / "wire_rider_warning", "zero", msg::RiderWarning{});
  msg::RiderWarning warning;
  warning.vehicle_id(1);
  stamp(warning.header(), t_s);
  warning.level(msg::WARNING_MEDIUM);
  write<msg::RiderWarningPubSubType>(corpus / "wire_rider_warning", "riding", warning);

  write<msg::RiderCommandPubSubType>(corpus / "wire_rider_command", "zero", msg::RiderCommand{});
  msg::RiderCommand command;
  command.vehicle_id(1);
  stamp(command.header(), t_s);
  write<msg::RiderCommandPubSubType>(corpus / "wire_rider_command", "riding", command);
  return 0;
}
