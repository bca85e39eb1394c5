#include "components/common/dds/security.hpp"

#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "components/common/config/config_file.hpp"
#include "components/common/dds/setup_error.hpp"

namespace leanguard::dds {
namespace {

// `relative` under `dir`, absolute (Fast DDS resolves file:// URIs against its own working
// directory), after the gate every configuration file passes and a test that it opens.
std::string checked_file(const std::string& dir, const std::string& relative) {
  const std::string path =
      std::filesystem::absolute(std::filesystem::path(dir) / relative).string();
  if (auto problem = config::config_file_problem(path)) {
    throw SetupError(path + ": DDS Security credentials (--secure " + dir + "): " + *problem);
  }
  if (!std::ifstream(path)) {
    throw SetupError(path + ": DDS Security credentials (--secure " + dir +
                     "): cannot be read (permissions?)");
  }
  return path;
}

void set_property(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& name,
                  const std::string& value) {
  auto& properties = qos.properties().properties();
  for (auto& property : properties) {
    if (property.name() == name) {
      property.value(value);
      return;
    }
  }
  properties.emplace_back(name, value);
}

}  // namespace

SecurityFiles security_files(const std::string& dir, const std::string& identity) {
  if (identity.empty() || identity.find('/') != std::string::npos || identity == "." ||
      identity == "..") {
    throw SetupError("DDS Security: '" + identity + "' cannot name an identity's folder");
  }
  SecurityFiles files;
  files.identity_ca = checked_file(dir, "identity_ca.pem");
  files.permissions_ca = checked_file(dir, "permissions_ca.pem");
  files.governance = checked_file(dir, "governance.p7s");
  files.identity_certificate = checked_file(dir, identity + "/cert.pem");
  files.private_key = checked_file(dir, identity + "/key.pem");
  files.permissions = checked_file(dir, identity + "/permissions.p7s");
  return files;
}

void enable_security(eprosima::fastdds::dds::DomainParticipantQos& qos,
                     const SecurityFiles& files) {
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  const std::vector<std::pair<std::string, std::string>> properties = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {auth + "identity_ca", "file://" + files.identity_ca},
      {auth + "identity_certificate", "file://" + files.identity_certificate},
      {auth + "private_key", "file://" + files.private_key},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {access + "permissions_ca", "file://" + files.permissions_ca},
      {access + "governance", "file://" + files.governance},
      {access + "permissions", "file://" + files.permissions},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  for (const auto& [name, value] : properties) set_property(qos, name, value);
}

}  // namespace leanguard::dds
