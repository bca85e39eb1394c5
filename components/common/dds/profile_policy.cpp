#include "components/common/dds/profile_policy.hpp"

#include <algorithm>

#include <fastdds/rtps/transport/TCPTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

namespace leanguard::dds {
namespace {

using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

bool is_loopback_or_shm(const Locator_t& locator) {
  if (locator.kind == LOCATOR_KIND_SHM) return true;
  if (locator.kind != LOCATOR_KIND_UDPv4 && locator.kind != LOCATOR_KIND_TCPv4) return false;
  return IPLocator::toIPv4string(locator).rfind("127.", 0) == 0;
}

template <class List>
void require_loopback(const List& locators, const std::string& list_name,
                      std::vector<std::string>& problems) {
  for (const auto& locator : locators) {
    if (!is_loopback_or_shm(locator)) {
      problems.push_back(list_name + " has " + IPLocator::ip_to_string(locator) +
                         ", which is neither 127.0.0.1 nor shared memory");
    }
  }
}

}  // namespace

NetworkScope required_scope(const std::string& profile_name) {
  return profile_name == "localhost" || profile_name == "localhost_shm" ||
                 profile_name == "localhost_udp" ||
                 profile_name == "discovery_client" || profile_name == "discovery_server"
             ? NetworkScope::kLoopbackOnly
             : NetworkScope::kAny;
}

std::vector<std::string> check_participant_qos(
    const eprosima::fastdds::dds::DomainParticipantQos& qos, NetworkScope scope) {
  namespace rtps = eprosima::fastdds::rtps;
  std::vector<std::string> problems;
  const auto& transport = qos.transport();
  const auto& builtin = qos.wire_protocol().builtin;

  if (transport.use_builtin_transports) {
    problems.emplace_back(
        "uses Fast DDS's built-in transports (UDPv4 on every interface plus multicast); set "
        "<useBuiltinTransports>false</useBuiltinTransports> and list <userTransports>");
  }
  if (transport.user_transports.empty()) problems.emplace_back("declares no <userTransports>");
  // Shared memory alone has no IP locator Fast DDS could pick: its discovery locators are SHM.
  const bool shm_only =
      !transport.user_transports.empty() &&
      std::all_of(transport.user_transports.begin(), transport.user_transports.end(),
                  [](const auto& descriptor) {
                    return std::dynamic_pointer_cast<rtps::SharedMemTransportDescriptor>(
                               descriptor) != nullptr;
                  });
  if (builtin.metatrafficUnicastLocatorList.empty() && !shm_only) {
    problems.emplace_back(
        "has an empty metatrafficUnicastLocatorList, so Fast DDS would pick discovery locators "
        "(and multicast) itself");
  }
  if (scope == NetworkScope::kAny) return problems;

  for (const auto& descriptor : transport.user_transports) {
    if (std::dynamic_pointer_cast<rtps::SharedMemTransportDescriptor>(descriptor)) continue;
    if (auto udp = std::dynamic_pointer_cast<rtps::UDPv4TransportDescriptor>(descriptor)) {
      if (udp->interfaceWhiteList.empty()) {
        problems.emplace_back("has a UDPv4 transport without an interfaceWhiteList of 127.0.0.1");
      }
      for (const auto& address : udp->interfaceWhiteList) {
        if (address.rfind("127.", 0) != 0) {
          problems.push_back("whitelists interface " + address + " on a UDPv4 transport");
        }
      }
      continue;
    }
    problems.emplace_back("has a transport other than UDPv4 on 127.0.0.1 or shared memory");
  }
  if (!builtin.metatrafficMulticastLocatorList.empty()) {
    problems.emplace_back("has metatraffic multicast locators");
  }
  if (!qos.wire_protocol().default_multicast_locator_list.empty()) {
    problems.emplace_back("has default multicast locators");
  }
  require_loopback(builtin.metatrafficUnicastLocatorList, "metatrafficUnicastLocatorList",
                   problems);
  require_loopback(builtin.initialPeersList, "initialPeersList", problems);
  require_loopback(qos.wire_protocol().default_unicast_locator_list, "defaultUnicastLocatorList",
                   problems);
  // Simple discovery over the unicast peers above, or a Discovery Server on this host: a
  // client (or server) finds its servers only at their own locators, so those must be loopback
  // too.
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  const DiscoveryProtocol_t protocol = builtin.discovery_config.discoveryProtocol;
  const bool client =
      protocol == DiscoveryProtocol_t::CLIENT || protocol == DiscoveryProtocol_t::SUPER_CLIENT;
  const bool server =
      protocol == DiscoveryProtocol_t::SERVER || protocol == DiscoveryProtocol_t::BACKUP;
  if (protocol != DiscoveryProtocol_t::SIMPLE && !client && !server) {
    problems.emplace_back("uses neither simple discovery nor a Discovery Server");
  }
  if (client && builtin.discovery_config.m_DiscoveryServers.empty()) {
    problems.emplace_back("is a Discovery Server client that lists no server");
  }
  for (const auto& remote : builtin.discovery_config.m_DiscoveryServers) {
    require_loopback(remote.metatrafficUnicastLocatorList, "a discovery server's locator list",
                     problems);
    if (!remote.metatrafficMulticastLocatorList.empty()) {
      problems.emplace_back("has a discovery server reached by multicast");
    }
  }
  return problems;
}

}  // namespace leanguard::dds
