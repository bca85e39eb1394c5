// A participant is created only from an existing, well-formed, known and compliant profile;
// every refusal names the file (and, for broken XML, the line).
#include <gtest/gtest.h>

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
  EXPECT_EQ(a.get_name(), "leanguard/vehicle_state");
  EXPECT_EQ(a.get_type_name(), "leanguard::msg::VehicleState");
}

TEST(Participant, MissingFileIsNamed) {
  auto config = leanguard::testing::localhost_config();
  config.profiles_file = "/nonexistent/profiles.xml";
  const auto message = setup_error(config);
  EXPECT_NE(message.find("/nonexistent/profiles.xml"), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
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
