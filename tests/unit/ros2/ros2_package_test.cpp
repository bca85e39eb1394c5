// The ROS 2 interface package leanguard_msgs (idl/ros2_package.py) reads LeanGuard's bytes. The
// package's own .idl files, compiled by fastddsgen here (a second reading of the types,
// independent of idl/), decode a sample of every LeanGuard topic type serialized by LeanGuard's
// types, to the same field values, and serialize back to the very same bytes; its enum fields
// are 4-byte integers whose constants carry the IDL's numbering. The package's files are one
// message per file with ROS 2's names.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "leanguard_idl/ComponentHealthPubSubTypes.h"
#include "leanguard_idl/PlantTruthPubSubTypes.h"
#include "leanguard_idl/RiderCommandPubSubTypes.h"
#include "leanguard_idl/RiderWarningPubSubTypes.h"
#include "leanguard_idl/RiskAssessmentPubSubTypes.h"
#include "leanguard_idl/RoadHorizonPubSubTypes.h"
#include "leanguard_idl/RoadPositionPubSubTypes.h"
#include "leanguard_idl/VehicleStatePubSubTypes.h"
#include "leanguard_msgs/msg/ComponentHealthPubSubTypes.h"
#include "leanguard_msgs/msg/PlantTruthPubSubTypes.h"
#include "leanguard_msgs/msg/RiderCommandPubSubTypes.h"
#include "leanguard_msgs/msg/RiderWarningPubSubTypes.h"
#include "leanguard_msgs/msg/RiskAssessmentPubSubTypes.h"
#include "leanguard_msgs/msg/RoadHorizonPubSubTypes.h"
#include "leanguard_msgs/msg/RoadPositionPubSubTypes.h"
#include "leanguard_msgs/msg/VehicleStatePubSubTypes.h"

namespace lg = leanguard::msg;
namespace ros = leanguard_msgs::msg;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

// Serializes `ours` with LeanGuard's type, decodes the bytes with the ROS package's type into
// `theirs`, and checks that the ROS type serializes it back to the same bytes.
template <class OurType, class RosType, class Ours, class Theirs>
void through_ros(Ours& ours, Theirs& theirs) {
  OurType our_type;
  RosType ros_type;
  SerializedPayload_t sent(our_type.getSerializedSizeProvider(&ours)());
  ASSERT_TRUE(our_type.serialize(&ours, &sent));
  ASSERT_TRUE(ros_type.deserialize(&sent, &theirs));
  SerializedPayload_t back(ros_type.getSerializedSizeProvider(&theirs)());
  ASSERT_TRUE(ros_type.serialize(&theirs, &back));
  ASSERT_EQ(back.length, sent.length);
  EXPECT_EQ(std::vector<std::uint8_t>(back.data, back.data + back.length),
            std::vector<std::uint8_t>(sent.data, sent.data + sent.length));
}

void set_header(lg::SampleHeader& h) {
  h.source_seq(4242);
  h.source_incarnation(0x1234567890abcdefULL);
  h.source_stamp().sim_time_s(12.5);
  h.publish_stamp().monotonic_ns(987654321);
  h.publish_stamp().realtime_ns(1798170000123456789LL);
}

void expect_header(const ros::SampleHeader& h) {
  EXPECT_EQ(h.source_seq(), 4242u);
  EXPECT_EQ(h.source_incarnation(), 0x1234567890abcdefULL);
  EXPECT_EQ(h.source_stamp().sim_time_s(), 12.5);
  EXPECT_EQ(h.publish_stamp().monotonic_ns(), 987654321);
  EXPECT_EQ(h.publish_stamp().realtime_ns(), 1798170000123456789LL);
}

}  // namespace

TEST(Ros2Package, VehicleStateDecodesFieldForField) {
  lg::VehicleState ours;
  ours.vehicle_id(7);
  set_header(ours.header());
  ours.x_m(1.5);
  ours.speed_mps(25.25);
  ours.roll_rad(-0.375);
  ours.steer_rad(0.0625);  // the last field: nothing before it shifted
  ros::VehicleState theirs;
  through_ros<lg::VehicleStatePubSubType, ros::VehicleStatePubSubType>(ours, theirs);
  EXPECT_EQ(theirs.vehicle_id(), 7u);
  expect_header(theirs.header());
  EXPECT_EQ(theirs.x_m(), 1.5);
  EXPECT_EQ(theirs.speed_mps(), 25.25);
  EXPECT_EQ(theirs.roll_rad(), -0.375);
  EXPECT_EQ(theirs.steer_rad(), 0.0625);
}

TEST(Ros2Package, RiderWarningEnumsAreFourByteIntegersNumberedAsInTheIdl) {
  lg::RiderWarning ours;
  ours.vehicle_id(3);
  set_header(ours.header());
  ours.level(lg::WARNING_STRONG);
  ours.cause(lg::CAUSE_CURVE_AHEAD);
  ours.unavailable_reason(lg::REASON_INVALID_INPUT);
  ours.recommended_speed_mps(13.5);
  ours.heartbeat(true);
  ours.has_recommendation(true);
  ours.hazard_end_distance_m(77.25);
  ros::RiderWarning theirs;
  through_ros<lg::RiderWarningPubSubType, ros::RiderWarningPubSubType>(ours, theirs);
  EXPECT_EQ(theirs.level(), ros::RiderWarning_Constants::WARNING_STRONG);
  EXPECT_EQ(theirs.cause(), ros::RiderWarning_Constants::CAUSE_CURVE_AHEAD);
  EXPECT_EQ(theirs.unavailable_reason(), ros::RiderWarning_Constants::REASON_INVALID_INPUT);
  EXPECT_EQ(ros::RiderWarning_Constants::WARNING_NONE,
            static_cast<std::uint32_t>(lg::WARNING_NONE));
  EXPECT_EQ(ros::RiderWarning_Constants::WARNING_UNAVAILABLE,
            static_cast<std::uint32_t>(lg::WARNING_UNAVAILABLE));
  EXPECT_EQ(theirs.recommended_speed_mps(), 13.5);
  EXPECT_TRUE(theirs.heartbeat());
  EXPECT_TRUE(theirs.has_recommendation());
  EXPECT_EQ(theirs.hazard_end_distance_m(), 77.25);
  expect_header(theirs.header());
}

TEST(Ros2Package, RoadHorizonSequenceOfNestedSamples) {
  lg::RoadHorizon ours;
  ours.vehicle_id(2);
  set_header(ours.header());
  ours.horizon_seq(9);
  ours.first_index(-3);
  ours.ds_m(1.0);
  for (int k = 0; k < 3; ++k) {
    lg::HorizonSample s;
    s.curvature_1pm(0.01 * (k + 1));
    s.road_width_m(3.5 + k);
    ours.samples().push_back(s);
  }
  ros::RoadHorizon theirs;
  through_ros<lg::RoadHorizonPubSubType, ros::RoadHorizonPubSubType>(ours, theirs);
  ASSERT_EQ(theirs.samples().size(), 3u);
  EXPECT_EQ(theirs.first_index(), -3);
  EXPECT_EQ(theirs.samples()[2].curvature_1pm(), 0.03);
  EXPECT_EQ(theirs.samples()[2].road_width_m(), 5.5);
}

TEST(Ros2Package, ComponentHealthStringsAndState) {
  lg::ComponentHealth ours;
  ours.contract_version(1);
  ours.contract_hash(0xfeedfacecafebeefULL);
  ours.component_name("risk_estimator");
  ours.instance_id(31337);
  set_header(ours.header());
  ours.state(lg::HEALTH_DEGRADED);
  ours.host("vm");
  ours.loop_overruns(5);
  ours.detail("inputs missing");
  ros::ComponentHealth theirs;
  through_ros<lg::ComponentHealthPubSubType, ros::ComponentHealthPubSubType>(ours, theirs);
  EXPECT_EQ(theirs.component_name(), "risk_estimator");
  EXPECT_EQ(theirs.state(), ros::ComponentHealth_Constants::HEALTH_DEGRADED);
  EXPECT_EQ(theirs.host(), "vm");
  EXPECT_EQ(theirs.detail(), "inputs missing");
  EXPECT_EQ(theirs.loop_overruns(), 5u);
}

TEST(Ros2Package, PlantTruthNestedTyresAndEvent) {
  lg::PlantTruth ours;
  ours.vehicle_id(4);
  set_header(ours.header());
  ours.front().utilization(0.5);
  ours.rear().mu_y_true(0.3);
  ours.first_event(lg::LOC_SLIDE_REAR);
  ours.first_event_time_s(8.75);
  ros::PlantTruth theirs;
  through_ros<lg::PlantTruthPubSubType, ros::PlantTruthPubSubType>(ours, theirs);
  EXPECT_EQ(theirs.front().utilization(), 0.5);
  EXPECT_EQ(theirs.rear().mu_y_true(), 0.3);
  EXPECT_EQ(theirs.first_event(), ros::PlantTruth_Constants::LOC_SLIDE_REAR);
  EXPECT_EQ(theirs.first_event_time_s(), 8.75);
}

TEST(Ros2Package, RiskAssessmentRoadPositionRiderCommand) {
  lg::RiskAssessment risk;
  risk.vehicle_id(5);
  risk.status(lg::RISK_NO_ADMISSIBLE_LEAN);
  risk.horizon_status(lg::HORIZON_SHORT);
  risk.exceedance_ahead(true);
  risk.ax_mps2(-2.5);
  ros::RiskAssessment ros_risk;
  through_ros<lg::RiskAssessmentPubSubType, ros::RiskAssessmentPubSubType>(risk, ros_risk);
  EXPECT_EQ(ros_risk.status(), ros::RiskAssessment_Constants::RISK_NO_ADMISSIBLE_LEAN);
  EXPECT_EQ(ros_risk.horizon_status(), ros::RiskAssessment_Constants::HORIZON_SHORT);
  EXPECT_TRUE(ros_risk.exceedance_ahead());
  EXPECT_EQ(ros_risk.ax_mps2(), -2.5);

  lg::RoadPosition position;
  position.status(lg::MATCH_OFF_MAP);
  position.s_m(123.25);
  position.horizon_seq(77);
  ros::RoadPosition ros_position;
  through_ros<lg::RoadPositionPubSubType, ros::RoadPositionPubSubType>(position, ros_position);
  EXPECT_EQ(ros_position.status(), ros::RoadPosition_Constants::MATCH_OFF_MAP);
  EXPECT_EQ(ros_position.s_m(), 123.25);
  EXPECT_EQ(ros_position.horizon_seq(), 77u);

  lg::RiderCommand command;
  command.override_longitudinal(true);
  command.longitudinal_accel_mps2(-1.5);
  command.valid_for_s(0.25);
  ros::RiderCommand ros_command;
  through_ros<lg::RiderCommandPubSubType, ros::RiderCommandPubSubType>(command, ros_command);
  EXPECT_TRUE(ros_command.override_longitudinal());
  EXPECT_FALSE(ros_command.override_steer());
  EXPECT_EQ(ros_command.longitudinal_accel_mps2(), -1.5);
  EXPECT_EQ(ros_command.valid_for_s(), 0.25);
}

// rosidl's rules for an interface package: one message per file, named after it in CamelCase,
// inside module <package>::msg; fields lower_snake_case; the package lists every file.
TEST(Ros2Package, OneMessagePerFileWithRosNames) {
  const std::filesystem::path package = LEANGUARD_ROS2_PACKAGE_DIR;
  std::ifstream cmake_file(package / "CMakeLists.txt");
  const std::string cmake((std::istreambuf_iterator<char>(cmake_file)), {});
  std::set<std::string> messages;
  for (const auto& entry : std::filesystem::directory_iterator(package / "msg")) {
    const std::string name = entry.path().stem().string();
    messages.insert(name);
    EXPECT_TRUE(std::regex_match(name, std::regex("[A-Z][A-Za-z0-9]*"))) << name;
    std::ifstream file(entry.path());
    const std::string text((std::istreambuf_iterator<char>(file)), {});
    const std::regex struct_re(R"(struct\s+(\w+)\s*\{)");
    std::vector<std::string> structs;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), struct_re);
         it != std::sregex_iterator(); ++it)
      structs.push_back((*it)[1]);
    ASSERT_EQ(structs.size(), 1u) << name;
    EXPECT_EQ(structs[0], name);
    EXPECT_NE(text.find("module leanguard_msgs {\n  module msg {"), std::string::npos) << name;
    EXPECT_EQ(text.find("enum "), std::string::npos) << name << ": rosidl takes no enums";
    const std::regex field_re(R"(\n      (?:@key )?[\w:<>, ]+ (\w+);)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), field_re);
         it != std::sregex_iterator(); ++it) {
      const std::string field = (*it)[1];
      EXPECT_TRUE(std::regex_match(field, std::regex("[a-z][a-z0-9_]*")) &&
                  field.find("__") == std::string::npos && field.back() != '_')
          << name << "." << field;
    }
    EXPECT_NE(cmake.find("\"msg/" + name + ".idl\""), std::string::npos) << name;
  }
  for (const char* top : {"VehicleState", "RoadPosition", "RoadHorizon", "RiskAssessment",
                          "RiderWarning", "ComponentHealth", "PlantTruth", "RiderCommand",
                          "SampleHeader", "Stamp", "HorizonSample", "TyreTruth"})
    EXPECT_TRUE(messages.count(top)) << top;
}
