// ROS 2 naming (topics.hpp): the names rmw_fastrtps forms for a ROS 2 package leanguard_msgs,
// spelled out here from ROS 2's rules ("rt/" + topic, <package>::msg::dds_::<Message>_), and
// the one QoS rule that comes with it.
#include <gtest/gtest.h>

#include <string>

#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/topics.hpp"

namespace lgd = leanguard::dds;
namespace msg = leanguard::msg;

TEST(Naming, LeanGuardNamingIsTheContractsOwn) {
  EXPECT_EQ(lgd::topic_name<msg::VehicleState>(lgd::Naming::kLeanGuard),
            std::string(LEANGUARD_TOPIC_PREFIX_VehicleState) + "vehicle_state");
  EXPECT_EQ(lgd::type_name<msg::VehicleState>(lgd::Naming::kLeanGuard),
            LEANGUARD_TYPE_NAME_VehicleState);
}

TEST(Naming, Ros2NamingIsWhatRmwFastrtpsFormsForTheTopicAndTheMessage) {
  EXPECT_EQ(lgd::topic_name<msg::VehicleState>(lgd::Naming::kRos2),
            "rt/leanguard/v1/vehicle_state");
  EXPECT_EQ(lgd::topic_name<msg::RiderWarning>(lgd::Naming::kRos2), "rt/leanguard/v1/warning");
  EXPECT_EQ(lgd::topic_name<msg::ComponentHealth>(lgd::Naming::kRos2), "rt/leanguard/health");
  EXPECT_EQ(lgd::type_name<msg::VehicleState>(lgd::Naming::kRos2),
            "leanguard_msgs::msg::dds_::VehicleState_");
  EXPECT_EQ(lgd::type_name<msg::RoadHorizon>(lgd::Naming::kRos2),
            "leanguard_msgs::msg::dds_::RoadHorizon_");
}

TEST(Naming, UnderRos2ABestEffortWriterBecomesReliableAndNothingElseChanges) {
  using namespace eprosima::fastdds::dds;
  lgd::ParticipantConfig ros2;
  ros2.naming = lgd::Naming::kRos2;
  lgd::ParticipantConfig own;

  DataWriterQos best_effort;
  best_effort.reliability().kind = BEST_EFFORT_RELIABILITY_QOS;
  best_effort.history().kind = KEEP_LAST_HISTORY_QOS;
  best_effort.history().depth = 1;
  DataWriterQos under_ros2 = best_effort;
  lgd::apply_naming(ros2, under_ros2);
  EXPECT_EQ(under_ros2.reliability().kind, RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(under_ros2.history().kind, KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(under_ros2.history().depth, 1);
  under_ros2.reliability().kind = BEST_EFFORT_RELIABILITY_QOS;
  EXPECT_TRUE(under_ros2 == best_effort);  // nothing but the reliability changed

  DataWriterQos under_own = best_effort;
  lgd::apply_naming(own, under_own);
  EXPECT_TRUE(under_own == best_effort);

  DataWriterQos reliable;
  reliable.reliability().kind = RELIABLE_RELIABILITY_QOS;
  DataWriterQos reliable_under_ros2 = reliable;
  lgd::apply_naming(ros2, reliable_under_ros2);
  EXPECT_TRUE(reliable_under_ros2 == reliable);
}
