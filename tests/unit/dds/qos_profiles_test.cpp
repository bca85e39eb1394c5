// The shipped endpoint profiles against docs/system.md's topic table (the independent truth here):
// per topic and timing mode the reliability, durability, history and deadline it prescribes,
// writer and reader sides compatible, and room for the 1000 vehicles of a deployment.
#include <gtest/gtest.h>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "components/common/dds/participant.hpp"
#include "tests/unit/dds/dds_test_support.hpp"

namespace {

using namespace eprosima::fastdds::dds;

struct Expected {
  std::string profile;
  ReliabilityQosPolicyKind reliability;
  DurabilityQosPolicyKind durability;
  HistoryQosPolicyKind history;
  bool has_deadline;
  bool automatic_liveliness = false;
  int depth = 1;  // KEEP_LAST's depth per key (per vehicle)
};

std::vector<Expected> system_md_table() {
  std::vector<Expected> table;
  // "realtime: best effort, keep last 1, no DDS deadline; lockstep: reliable, keep all" for
  // vehicle_state and the topics "as vehicle_state" (road_position, risk); plant_truth and
  // rider_command follow the state they accompany.
  for (const char* topic :
       {"vehicle_state", "road_position", "risk", "plant_truth", "rider_command"}) {
    table.push_back({std::string(topic) + ".realtime", BEST_EFFORT_RELIABILITY_QOS,
                     VOLATILE_DURABILITY_QOS, KEEP_LAST_HISTORY_QOS, false});
    table.push_back({std::string(topic) + ".lockstep", RELIABLE_RELIABILITY_QOS,
                     VOLATILE_DURABILITY_QOS, KEEP_ALL_HISTORY_QOS, false});
  }
  table.push_back({"road_horizon", RELIABLE_RELIABILITY_QOS, TRANSIENT_LOCAL_DURABILITY_QOS,
                   KEEP_LAST_HISTORY_QOS, false});
  // warning: "reliable, transient local; realtime: keep last 1 per vehicle, deadline 500 ms;
  // lockstep: keep last 1000 per vehicle, no deadline".
  table.push_back({"warning.realtime", RELIABLE_RELIABILITY_QOS, TRANSIENT_LOCAL_DURABILITY_QOS,
                   KEEP_LAST_HISTORY_QOS, true});
  table.push_back({"warning.lockstep", RELIABLE_RELIABILITY_QOS, TRANSIENT_LOCAL_DURABILITY_QOS,
                   KEEP_LAST_HISTORY_QOS, false, false, 1000});
  table.push_back({"health", RELIABLE_RELIABILITY_QOS, TRANSIENT_LOCAL_DURABILITY_QOS,
                   KEEP_LAST_HISTORY_QOS, false, true});
  return table;
}

class QosProfiles : public ::testing::Test {
 protected:
  leanguard::dds::Participant participant{leanguard::testing::localhost_config()};
};

}  // namespace

TEST_F(QosProfiles, MatchTheSystemTopicTable) {
  for (const auto& expected : system_md_table()) {
    SCOPED_TRACE(expected.profile);
    DataWriterQos writer;
    DataReaderQos reader;
    ASSERT_EQ(participant.publisher().get_datawriter_qos_from_profile(expected.profile, writer),
              ReturnCode_t::RETCODE_OK);
    ASSERT_EQ(participant.subscriber().get_datareader_qos_from_profile(expected.profile, reader),
              ReturnCode_t::RETCODE_OK);
    EXPECT_EQ(writer.reliability().kind, expected.reliability);
    EXPECT_EQ(reader.reliability().kind, expected.reliability);
    EXPECT_EQ(writer.durability().kind, expected.durability);
    EXPECT_EQ(reader.durability().kind, expected.durability);
    EXPECT_EQ(writer.history().kind, expected.history);
    EXPECT_EQ(reader.history().kind, expected.history);
    if (expected.history == KEEP_LAST_HISTORY_QOS) {
      EXPECT_EQ(writer.history().depth, expected.depth);  // keep last N per key (per vehicle)
      EXPECT_EQ(reader.history().depth, expected.depth);
    }
    const bool writer_deadline = writer.deadline().period != eprosima::fastrtps::c_TimeInfinite;
    EXPECT_EQ(writer_deadline, expected.has_deadline);
    // A reader may not request a shorter deadline than the writer offers, or they never match.
    EXPECT_FALSE(reader.deadline().period < writer.deadline().period);
    if (expected.automatic_liveliness) {
      EXPECT_EQ(writer.liveliness().kind, AUTOMATIC_LIVELINESS_QOS);
      EXPECT_NE(writer.liveliness().lease_duration, eprosima::fastrtps::c_TimeInfinite);
    }
    // Many vehicles per deployment: one instance per vehicle, at least 1000 of them.
    EXPECT_GE(writer.resource_limits().max_instances, 1000);
    EXPECT_GE(reader.resource_limits().max_instances, 1000);
  }
}

// The warning's deadline (docs/system.md's table: 500 ms) is a display's verdict that the
// arbiter has gone; the per-sample topics have none (MatchTheSystemTopicTable).
TEST_F(QosProfiles, WarningDeadlineIsHalfASecond) {
  for (const char* side : {"writer", "reader"}) {
    SCOPED_TRACE(side);
    eprosima::fastrtps::Duration_t period;
    if (std::string(side) == "writer") {
      DataWriterQos writer;
      ASSERT_EQ(participant.publisher().get_datawriter_qos_from_profile("warning.realtime", writer),
                ReturnCode_t::RETCODE_OK);
      period = writer.deadline().period;
    } else {
      DataReaderQos reader;
      ASSERT_EQ(
          participant.subscriber().get_datareader_qos_from_profile("warning.realtime", reader),
          ReturnCode_t::RETCODE_OK);
      period = reader.deadline().period;
    }
    EXPECT_DOUBLE_EQ(static_cast<double>(period.to_ns()) * 1e-9, 0.5);
  }
}

TEST_F(QosProfiles, EveryWireTypeHasItsProfilesInBothModes) {
  // What the typed endpoints will ask for exists, for writers and readers, in both modes.
  for (auto mode : {leanguard::dds::TimingMode::kRealtime, leanguard::dds::TimingMode::kLockstep}) {
    const std::vector<std::string> names = {
        leanguard::dds::qos_profile_name<leanguard::msg::VehicleState>(mode),
        leanguard::dds::qos_profile_name<leanguard::msg::RoadPosition>(mode),
        leanguard::dds::qos_profile_name<leanguard::msg::RoadHorizon>(mode),
        leanguard::dds::qos_profile_name<leanguard::msg::RiskAssessment>(mode),
        leanguard::dds::qos_profile_name<leanguard::msg::RiderWarning>(mode),
        leanguard::dds::qos_profile_name<leanguard::msg::ComponentHealth>(mode),
        leanguard::dds::qos_profile_name<leanguard::msg::PlantTruth>(mode),
        leanguard::dds::qos_profile_name<leanguard::msg::RiderCommand>(mode)};
    for (const auto& name : names) {
      DataWriterQos writer;
      DataReaderQos reader;
      EXPECT_EQ(participant.publisher().get_datawriter_qos_from_profile(name, writer),
                ReturnCode_t::RETCODE_OK)
          << name;
      EXPECT_EQ(participant.subscriber().get_datareader_qos_from_profile(name, reader),
                ReturnCode_t::RETCODE_OK)
          << name;
    }
  }
}
