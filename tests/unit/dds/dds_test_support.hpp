#pragma once
// Shared by the DDS layer's tests: the domain ctest gave this binary, and temporary XML files.

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "components/common/dds/participant.hpp"

namespace leanguard::testing {

inline int test_domain() {
  const char* domain = std::getenv("LEANGUARD_DOMAIN");
  return domain ? std::atoi(domain) : 0;
}

inline dds::ParticipantConfig localhost_config(dds::TimingMode mode = dds::TimingMode::kRealtime) {
  return {test_domain(), LEANGUARD_PROFILES_XML, "localhost", mode, dds::Naming::kLeanGuard, "", "", ""};
}

// Writes `text` to a fresh file in the temp directory and returns its path.
inline std::string write_temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("leanguard_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

// A profiles file with one participant profile built from `rtps_body` (the inside of <rtps>).
inline std::string profile_xml(const std::string& profile_name, const std::string& rtps_body,
                               const std::string& transports = "") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\"><profiles>\n" +
         transports + "<participant profile_name=\"" + profile_name + "\"><rtps>\n" + rtps_body +
         "\n</rtps></participant></profiles></dds>\n";
}

}  // namespace leanguard::testing
