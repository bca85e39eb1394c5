// The start-up guard against Fast DDS's silent fallback to built-in transports (UDP on every
// interface plus multicast): shipped profiles pass, each way of breaking the rules is caught.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "components/common/dds/profile_policy.hpp"
#include "tests/unit/dds/dds_test_support.hpp"

namespace {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastdds::dds::DomainParticipantQos;
using leanguard::dds::check_participant_qos;
using leanguard::dds::NetworkScope;

DomainParticipantQos qos_of(const std::string& profile) {
  leanguard::dds::load_profiles_file(LEANGUARD_PROFILES_XML);
  DomainParticipantQos qos;
  EXPECT_EQ(
      DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(profile, qos),
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      << profile;
  return qos;
}

DomainParticipantQos qos_from_xml(const std::string& profile, const std::string& rtps,
                                  const std::string& transports = "") {
  const auto file = leanguard::testing::write_temp_file(
      profile + ".xml", leanguard::testing::profile_xml(profile, rtps, transports));
  leanguard::dds::load_profiles_file(file);
  DomainParticipantQos qos;
  EXPECT_EQ(
      DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(profile, qos),
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  return qos;
}

const std::string kLoopbackTransport =
    "<transport_descriptors><transport_descriptor><transport_id>%ID%</transport_id><type>UDPv4</"
    "type>"
    "<interfaceWhiteList><address>%ADDR%</address></interfaceWhiteList></transport_descriptor>"
    "</transport_descriptors>";

std::string udp_transport(const std::string& id, const std::string& address) {
  std::string t = kLoopbackTransport;
  t.replace(t.find("%ID%"), 4, id);
  t.replace(t.find("%ADDR%"), 6, address);
  return t;
}

const std::string kUnicastMeta =
    "<builtin><metatrafficUnicastLocatorList><locator><udpv4><address>127.0.0.1</address></udpv4>"
    "</locator></metatrafficUnicastLocatorList></builtin>";

}  // namespace

TEST(ProfilePolicy, ShippedLocalhostProfilesAreLoopbackOnly) {
  for (const char* profile : {"localhost", "localhost_shm", "localhost_udp", "discovery_client",
                              "discovery_server"}) {
    EXPECT_EQ(leanguard::dds::required_scope(profile), NetworkScope::kLoopbackOnly) << profile;
    const auto problems = check_participant_qos(qos_of(profile), NetworkScope::kLoopbackOnly);
    EXPECT_TRUE(problems.empty()) << profile << ": " << problems.front();
  }
}

TEST(ProfilePolicy, SharedMemoryAloneNeedsNoMetatrafficLocators) {
  // With no IP transport there is no IP locator Fast DDS could pick for discovery.
  const std::string shm =
      "<transport_descriptors><transport_descriptor><transport_id>t_shm</transport_id>"
      "<type>SHM</type></transport_descriptor></transport_descriptors>";
  const auto qos =
      qos_from_xml("policy_shm",
                   "<userTransports><transport_id>t_shm</transport_id></userTransports>"
                   "<useBuiltinTransports>false</useBuiltinTransports>",
                   shm);
  EXPECT_TRUE(check_participant_qos(qos, NetworkScope::kLoopbackOnly).empty());
}

TEST(ProfilePolicy, ShippedMultiHostProfilesNameTheirTransports) {
  for (const char* profile : {"lan"}) {
    EXPECT_TRUE(check_participant_qos(qos_of(profile), NetworkScope::kAny).empty()) << profile;
  }
  // ... and the LAN profile could never pass for a loopback one.
  EXPECT_FALSE(check_participant_qos(qos_of("lan"), NetworkScope::kLoopbackOnly).empty());
}

TEST(ProfilePolicy, BuiltinTransportsAreRefusedInEveryScope) {
  // A profile that forgets <useBuiltinTransports>: Fast DDS would use UDP on all interfaces.
  const auto qos = qos_from_xml("policy_builtin", "<name>x</name>");
  EXPECT_FALSE(check_participant_qos(qos, NetworkScope::kAny).empty());
  EXPECT_FALSE(check_participant_qos(qos, NetworkScope::kLoopbackOnly).empty());
}

TEST(ProfilePolicy, MissingMetatrafficUnicastIsRefused) {
  const auto qos =
      qos_from_xml("policy_nometa",
                   "<userTransports><transport_id>t_nometa</transport_id></userTransports>"
                   "<useBuiltinTransports>false</useBuiltinTransports>",
                   udp_transport("t_nometa", "127.0.0.1"));
  const auto problems = check_participant_qos(qos, NetworkScope::kAny);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("metatrafficUnicastLocatorList"), std::string::npos);
}

TEST(ProfilePolicy, NonLoopbackWhitelistAndLocatorsAreRefusedForLocalhost) {
  const auto qos = qos_from_xml(
      "policy_eth",
      "<userTransports><transport_id>t_eth</transport_id></userTransports>"
      "<useBuiltinTransports>false</useBuiltinTransports>"
      "<builtin><metatrafficUnicastLocatorList><locator><udpv4><address>192.0.2.7</address></udpv4>"
      "</locator></metatrafficUnicastLocatorList></builtin>",
      udp_transport("t_eth", "192.0.2.7"));
  EXPECT_TRUE(check_participant_qos(qos, NetworkScope::kAny).empty());
  const auto problems = check_participant_qos(qos, NetworkScope::kLoopbackOnly);
  EXPECT_EQ(problems.size(), 2u);  // the whitelist and the metatraffic locator
}

TEST(ProfilePolicy, MulticastIsRefusedForLocalhost) {
  const auto qos = qos_from_xml(
      "policy_mcast",
      "<userTransports><transport_id>t_mcast</transport_id></userTransports>"
      "<useBuiltinTransports>false</useBuiltinTransports>"
      "<builtin><metatrafficUnicastLocatorList><locator><udpv4><address>127.0.0.1</address></udpv4>"
      "</locator></metatrafficUnicastLocatorList><metatrafficMulticastLocatorList><locator><udpv4>"
      "<address>239.255.0.1</address></udpv4></locator></metatrafficMulticastLocatorList></"
      "builtin>",
      udp_transport("t_mcast", "127.0.0.1"));
  const auto problems = check_participant_qos(qos, NetworkScope::kLoopbackOnly);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("multicast"), std::string::npos);
}

TEST(ProfilePolicy, ALoopbackProfileWrittenByHandPasses) {
  // The control for the refusals above: the same shape with every address on loopback passes.
  const auto qos = qos_from_xml("policy_ok",
                                "<userTransports><transport_id>t_ok</transport_id></userTransports>"
                                "<useBuiltinTransports>false</useBuiltinTransports>" +
                                    kUnicastMeta,
                                udp_transport("t_ok", "127.0.0.1"));
  EXPECT_TRUE(check_participant_qos(qos, NetworkScope::kLoopbackOnly).empty());
}

TEST(ProfilePolicy, ADiscoveryServerOffLoopbackIsRefusedForLocalhost) {
  // A client whose own locators are loopback but whose server is on another host: its
  // discovery would leave the host.
  const auto client = [](const std::string& name, const std::string& server_address) {
    return qos_from_xml(
        name,
        "<userTransports><transport_id>t_" + name + "</transport_id></userTransports>"
        "<useBuiltinTransports>false</useBuiltinTransports>"
        "<builtin><discovery_config><discoveryProtocol>CLIENT</discoveryProtocol>"
        "<discoveryServersList><RemoteServer prefix=\"44.53.00.5f.45.50.52.4f.53.49.4d.41\">"
        "<metatrafficUnicastLocatorList><locator><udpv4><address>" +
            server_address +
            "</address><port>11811</port></udpv4></locator></metatrafficUnicastLocatorList>"
            "</RemoteServer></discoveryServersList></discovery_config>"
            "<metatrafficUnicastLocatorList><locator><udpv4><address>127.0.0.1</address>"
            "</udpv4></locator></metatrafficUnicastLocatorList></builtin>",
        udp_transport("t_" + name, "127.0.0.1"));
  };
  EXPECT_TRUE(check_participant_qos(client("policy_ds_lo", "127.0.0.1"),
                                    NetworkScope::kLoopbackOnly).empty());
  const auto problems =
      check_participant_qos(client("policy_ds_far", "192.0.2.7"), NetworkScope::kLoopbackOnly);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("discovery server"), std::string::npos) << problems[0];
  EXPECT_TRUE(check_participant_qos(client("policy_ds_far2", "192.0.2.7"), NetworkScope::kAny)
                  .empty());
}
