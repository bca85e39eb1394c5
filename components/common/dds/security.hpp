#pragma once
// LeanGuard's secure deployment (DDS Security, docs/security.md): the credentials one process
// identity reads from a directory laid out by launch_scripts/make_certs.sh, and the participant
// properties that turn on Fast DDS's built-in plugins with them (authentication PKI-DH, access
// control with signed governance and permissions, AES-GCM-GMAC encryption). They add to
// whichever participant profile was chosen and change none of its transports, so the profile
// policy (profile_policy.hpp) holds as for a plain participant.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <string>

namespace leanguard::dds {

// Absolute paths of the six files Fast DDS needs for one identity.
struct SecurityFiles {
  std::string identity_ca;           // DIR/identity_ca.pem
  std::string identity_certificate;  // DIR/<identity>/cert.pem
  std::string private_key;           // DIR/<identity>/key.pem
  std::string permissions_ca;        // DIR/permissions_ca.pem
  std::string governance;            // DIR/governance.p7s
  std::string permissions;           // DIR/<identity>/permissions.p7s
};

// The credentials of `identity` (a program name) in `dir`. Checked before any participant
// exists: a SetupError names the first file that is missing, not a regular file or unreadable.
SecurityFiles security_files(const std::string& dir, const std::string& identity);

// Sets the dds.sec.* properties of `qos` for `files` (replacing any the profile set).
void enable_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files);

}  // namespace leanguard::dds
