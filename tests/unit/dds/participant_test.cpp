// A participant is created only from an existing, well-formed, known and compliant profile;
// every refusal names the file (and, for broken XML, the line). Discovery shows the name a
// participant was given.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <mutex>
#include <regex>
#include <set>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "components/common/dds/participant.hpp"
#include "tests/unit/dds/dds_test_support.hpp"

using leanguard::dds::Participant;
using leanguard::dds::ParticipantConfig;
using leanguard::dds::SetupError;

namespace {

std::string setup_error(const ParticipantConfig& config) {
  try {
    Participant participant(config);
  } catch (const SetupError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Participant, StartsFromTheShippedLocalhostProfile) {
  Participant participant(leanguard::testing::localhost_config());
  EXPECT_EQ(participant.get().get_domain_id(), leanguard::testing::test_domain());
  // Topics are created once per type and shared by every endpoint.
  auto& a = participant.topic<leanguard::msg::VehicleState>();
  auto& b = participant.topic<leanguard::msg::VehicleState>();
  EXPECT_EQ(&a, &b);
  // docs/system.md, "The wire contract": data topics carry the contract version, type names
  // the IDL name and 16 hex digits of the type's hash; health's names never change.
  EXPECT_EQ(a.get_name(), "leanguard/v1/vehicle_state");
  EXPECT_TRUE(
      std::regex_match(a.get_type_name(), std::regex("leanguard::msg::VehicleState_[0-9a-f]{16}")))
      << a.get_type_name();
  auto& health = participant.topic<leanguard::msg::ComponentHealth>();
  EXPECT_EQ(health.get_name(), "leanguard/health");
  EXPECT_EQ(health.get_type_name(), "leanguard::msg::ComponentHealth");
}

TEST(Participant, MissingFileIsNamed) {
  auto config = leanguard::testing::localhost_config();
  config.profiles_file = "/nonexistent/profiles.xml";
  const auto message = setup_error(config);
  EXPECT_NE(message.find("/nonexistent/profiles.xml"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot open file (no such file)"), std::string::npos) << message;
}

// The gate every configuration file passes (components/common/config/config_file.hpp): neither
// is read, so /dev/zero cannot grow tinyxml2's buffer without bound.
TEST(Participant, DirectoryOrDeviceIsRefusedUnread) {
  auto config = leanguard::testing::localhost_config();
  config.profiles_file = std::filesystem::temp_directory_path().string();
  std::string message = setup_error(config);
  EXPECT_NE(message.find(config.profiles_file + ": DDS profiles file: not a regular file (a "
                                                "directory)"),
            std::string::npos)
      << message;
  config.profiles_file = "/dev/zero";
  message = setup_error(config);
  EXPECT_NE(message.find("/dev/zero: DDS profiles file: not a regular file (a character device)"),
            std::string::npos)
      << message;
}

TEST(Participant, BrokenXmlNamesFileAndLine) {
  auto config = leanguard::testing::localhost_config();
  config.profiles_file = leanguard::testing::write_temp_file(
      "broken.xml",
      "<?xml version=\"1.0\"?>\n<dds>\n<profiles>\n<participant>\n</profiles>\n</dds>\n");
  const auto message = setup_error(config);
  // tinyxml2 names the element left open, <participant> on line 4.
  EXPECT_NE(message.find(config.profiles_file + ":4:"), std::string::npos) << message;
  EXPECT_NE(message.find("participant"), std::string::npos) << message;
}

TEST(Participant, ElementFastDdsDoesNotKnowIsRefused) {
  // Well-formed XML, but Fast DDS rejects the whole file for one unknown tag.
  auto config = leanguard::testing::localhost_config();
  config.profile_name = "unknown_tag";
  config.profiles_file = leanguard::testing::write_temp_file(
      "unknown_tag.xml",
      leanguard::testing::profile_xml("unknown_tag",
                                      "<use_default_transports>false</use_default_transports>"));
  const auto message = setup_error(config);
  EXPECT_NE(message.find("rejected"), std::string::npos) << message;
}

TEST(Participant, UnknownProfileIsNamed) {
  auto config = leanguard::testing::localhost_config();
  config.profile_name = "no_such_profile";
  const auto message = setup_error(config);
  EXPECT_NE(message.find("no_such_profile"), std::string::npos) << message;
}

TEST(Participant, ProfileFallingBackToBuiltinTransportsIsRefused) {
  auto config = leanguard::testing::localhost_config();
  config.profile_name = "falls_back";
  config.profiles_file = leanguard::testing::write_temp_file(
      "falls_back.xml", leanguard::testing::profile_xml("falls_back", "<name>x</name>"));
  const auto message = setup_error(config);
  EXPECT_NE(message.find("built-in transports"), std::string::npos) << message;
}

TEST(Participant, DomainOutOfRangeIsRefused) {
  auto config = leanguard::testing::localhost_config();
  config.domain_id = 233;
  EXPECT_NE(setup_error(config).find("233"), std::string::npos);
}

namespace {

// Records the names of the participants discovery reports.
class NameRecorder : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      eprosima::fastdds::dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard lock(mutex_);
    names_.insert(info.info.m_participantName.to_string());
  }
  bool saw(const std::string& name) {
    std::lock_guard lock(mutex_);
    return names_.count(name) > 0;
  }

 private:
  std::mutex mutex_;
  std::set<std::string> names_;
};

bool discovered_within(NameRecorder& recorder, const std::string& name, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (recorder.saw(name)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return recorder.saw(name);
}

}  // namespace

TEST(Participant, DiscoveryShowsTheNameItWasGiven) {
  NameRecorder recorder;
  Participant observer(leanguard::testing::localhost_config(), &recorder);
  auto named = leanguard::testing::localhost_config();
  named.participant_name = "leanguard/participant_test_" + std::to_string(::getpid());
  Participant participant(named);
  EXPECT_TRUE(discovered_within(recorder, named.participant_name, 10.0));
  // Without a name the profile's <name> stands (config/dds/leanguard_profiles.xml: leanguard).
  Participant unnamed(leanguard::testing::localhost_config());
  EXPECT_TRUE(discovered_within(recorder, "leanguard", 10.0));
}
