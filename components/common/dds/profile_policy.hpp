#pragma once
// What LeanGuard demands of a participant profile before it joins a domain. Fast DDS silently
// falls back to its built-in transports (UDPv4 on every interface plus multicast to
// 239.255.0.1) when a profile does not name its own, so a typo in a deployment's XML would put
// traffic on the vehicle network unnoticed; these checks turn that into a refusal to start.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <string>
#include <vector>

namespace leanguard::dds {

enum class NetworkScope {
  kLoopbackOnly,  // every locator (discovery servers' included) on 127.0.0.1 or shared memory,
                  // no multicast at all
  kAny            // multi-host profiles (lan, or a copy of discovery_client naming another host)
};

// The scope a profile must honour: "localhost", "localhost_shm", "localhost_udp",
// "discovery_client" and "discovery_server" are loopback-only by contract (docs/system.md).
NetworkScope required_scope(const std::string& profile_name);

// Every way `qos` breaks the policy, one human-readable line each; empty when it complies.
std::vector<std::string> check_participant_qos(
    const eprosima::fastdds::dds::DomainParticipantQos& qos, NetworkScope scope);

}  // namespace leanguard::dds
