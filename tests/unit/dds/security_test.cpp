// DDS Security credentials (components/common/dds/security.hpp): the six files of one identity
// are found in make_certs.sh's layout, a missing one is named before any participant exists, and
// the participant properties name Fast DDS's built-in plugins with those files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "components/common/dds/security.hpp"
#include "components/common/dds/setup_error.hpp"

namespace fs = std::filesystem;
using leanguard::dds::SetupError;

namespace {

// A credentials folder with placeholder files (their contents matter to Fast DDS only).
fs::path make_credentials_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("leanguard_security_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "road_map");
  for (const char* file : {"identity_ca.pem", "permissions_ca.pem", "governance.p7s",
                           "road_map/cert.pem", "road_map/key.pem", "road_map/permissions.p7s"}) {
    std::ofstream(dir / file) << "placeholder\n";
  }
  return dir;
}

std::string setup_error(const std::string& dir, const std::string& identity) {
  try {
    leanguard::dds::security_files(dir, identity);
  } catch (const SetupError& e) {
    return e.what();
  }
  return "";
}

std::map<std::string, std::string> properties_of(
    const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  std::map<std::string, std::string> found;
  for (const auto& property : qos.properties().properties()) {
    found[property.name()] = property.value();
  }
  return found;
}

}  // namespace

TEST(SecurityFiles, FindsTheIdentitysFilesAsAbsolutePaths) {
  const fs::path dir = make_credentials_dir("complete");
  const auto files = leanguard::dds::security_files(dir.string(), "road_map");
  EXPECT_EQ(files.identity_ca, (dir / "identity_ca.pem").string());
  EXPECT_EQ(files.permissions_ca, (dir / "permissions_ca.pem").string());
  EXPECT_EQ(files.governance, (dir / "governance.p7s").string());
  EXPECT_EQ(files.identity_certificate, (dir / "road_map/cert.pem").string());
  EXPECT_EQ(files.private_key, (dir / "road_map/key.pem").string());
  EXPECT_EQ(files.permissions, (dir / "road_map/permissions.p7s").string());
  fs::remove_all(dir);
}

TEST(SecurityFiles, AMissingFileIsNamed) {
  const fs::path dir = make_credentials_dir("missing");
  // Another identity's folder does not exist at all.
  std::string message = setup_error(dir.string(), "plant");
  EXPECT_NE(message.find((dir / "plant/cert.pem").string() + ": DDS Security credentials"),
            std::string::npos)
      << message;
  fs::remove(dir / "governance.p7s");
  message = setup_error(dir.string(), "road_map");
  EXPECT_NE(message.find((dir / "governance.p7s").string()), std::string::npos) << message;
  EXPECT_NE(message.find("no such file"), std::string::npos) << message;
  fs::remove_all(dir);
}

TEST(SecurityFiles, ADirectoryInPlaceOfAFileIsRefused) {
  const fs::path dir = make_credentials_dir("directory");
  fs::remove(dir / "road_map/key.pem");
  fs::create_directory(dir / "road_map/key.pem");
  const std::string message = setup_error(dir.string(), "road_map");
  EXPECT_NE(message.find((dir / "road_map/key.pem").string()), std::string::npos) << message;
  EXPECT_NE(message.find("not a regular file"), std::string::npos) << message;
  fs::remove_all(dir);
}

TEST(SecurityFiles, AnIdentityCannotLeaveItsFolder) {
  const fs::path dir = make_credentials_dir("escape");
  for (const char* identity : {"", "..", ".", "road_map/../road_map"}) {
    EXPECT_NE(setup_error(dir.string(), identity).find("cannot name an identity's folder"),
              std::string::npos)
        << identity;
  }
  fs::remove_all(dir);
}

TEST(EnableSecurity, NamesTheBuiltinPluginsAndReplacesAProfilesOwnValues) {
  const fs::path dir = make_credentials_dir("properties");
  const auto files = leanguard::dds::security_files(dir.string(), "road_map");
  eprosima::fastdds::dds::DomainParticipantQos qos;
  qos.properties().properties().emplace_back("dds.sec.auth.plugin", "something.else");
  qos.properties().properties().emplace_back("fastdds.unrelated", "kept");
  const std::size_t before = qos.properties().properties().size();
  leanguard::dds::enable_security(qos, files);
  const auto found = properties_of(qos);
  // Nine dds.sec.* properties, one of which replaced the profile's.
  EXPECT_EQ(qos.properties().properties().size(), before + 8);
  EXPECT_EQ(found.at("fastdds.unrelated"), "kept");
  EXPECT_EQ(found.at("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(found.at("dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(found.at("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  EXPECT_EQ(found.at(auth + "identity_ca"), "file://" + (dir / "identity_ca.pem").string());
  EXPECT_EQ(found.at(auth + "identity_certificate"),
            "file://" + (dir / "road_map/cert.pem").string());
  EXPECT_EQ(found.at(auth + "private_key"), "file://" + (dir / "road_map/key.pem").string());
  EXPECT_EQ(found.at(access + "permissions_ca"), "file://" + (dir / "permissions_ca.pem").string());
  EXPECT_EQ(found.at(access + "governance"), "file://" + (dir / "governance.p7s").string());
  EXPECT_EQ(found.at(access + "permissions"),
            "file://" + (dir / "road_map/permissions.p7s").string());
  fs::remove_all(dir);
}
