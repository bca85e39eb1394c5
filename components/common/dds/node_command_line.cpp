#include "components/common/dds/node_command_line.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/log/Log.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "components/common/config/config_dir.hpp"
#include "components/common/config/vehicle_slice.hpp"

namespace leanguard::dds {

std::string default_profiles_file() {
  if (const char* file = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); file && *file) return file;
  return config::config_dir() + "/dds/leanguard_profiles.xml";
}

std::string participant_name(const std::string& program, std::vector<std::uint32_t> vehicle_ids) {
  std::string name = "leanguard/" + program + "/vehicles=";
  if (vehicle_ids.empty()) return name + "all";
  // Fast DDS keeps a participant's name in a string_255.
  constexpr std::size_t kMaxName = 255;
  constexpr std::string_view kMore = ",...";
  const std::size_t head = name.size();
  const auto ranges = config::VehicleSlice::of(std::move(vehicle_ids)).ranges();
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const auto [lo, hi] = ranges[i];
    std::string run = name.size() > head ? "," : "";
    run += std::to_string(lo);
    if (hi != lo) run.append("-").append(std::to_string(hi));
    if (name.size() + run.size() + (i + 1 < ranges.size() ? kMore.size() : 0) > kMaxName) {
      return name + std::string(kMore);
    }
    name += run;
  }
  return name;
}

NodeCommandLine::NodeCommandLine(std::string program, std::string description,
                                 std::string default_config)
    : app_(std::move(description), program) {
  options_.program = std::move(program);
  if (const char* domain = std::getenv("LEANGUARD_DOMAIN"); domain && *domain) {
    // Validated like the flag: a bad environment value is a bad flag, not a silent 0.
    app_.add_option("--domain", options_.domain_id, "DDS domain id (env LEANGUARD_DOMAIN)")
        ->check(CLI::Range(0, 232))
        ->envname("LEANGUARD_DOMAIN");
  } else {
    app_.add_option("--domain", options_.domain_id, "DDS domain id (env LEANGUARD_DOMAIN)")
        ->check(CLI::Range(0, 232))
        ->capture_default_str();
  }
  auto* config = app_.add_option("--config", options_.config_file, "node parameters (YAML)")
                     ->check(CLI::ExistingFile);
  if (!default_config.empty()) {
    // The shipped node config applies without --config: read and checked like a given one.
    options_.config_file = config::config_dir() + "/" + default_config;
    config->capture_default_str();
  }
  options_.dds_profiles_file = default_profiles_file();
  app_.add_option("--dds-profiles", options_.dds_profiles_file,
                  "Fast DDS XML profiles file (default: FASTRTPS_DEFAULT_PROFILES_FILE, else "
                  "dds/leanguard_profiles.xml of the shipped configs)")
      ->capture_default_str();
  app_.add_option(
          "--dds-profile", options_.dds_profile,
          "participant profile in that file: localhost, localhost_shm, localhost_udp, lan, "
          "discovery_client, ...")
      ->envname("LEANGUARD_DDS_PROFILE")
      ->capture_default_str();
  app_.add_option("--mode", mode_text_, "timing mode, picks the per-sample QoS profiles")
      ->check(CLI::IsMember({"realtime", "lockstep"}))
      ->capture_default_str();
  app_.add_option("--naming", naming_text_,
                  "topic and type names on the wire: leanguard, or ros2 (rt/ topics, "
                  "leanguard_msgs types; env LEANGUARD_NAMING; default: the config's naming key)")
      ->envname("LEANGUARD_NAMING")
      ->check(CLI::IsMember({"leanguard", "ros2"}));
  app_.add_option("--serve-vehicles", serve_vehicles_text_,
                  "serve only these vehicles, a slice like 1-100,200 (sharding: each process of "
                  "a kind takes its slice; default: the config's serve_vehicles key, else all)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            std::string error;
            return config::VehicleSlice::parse(text, error) ? std::string() : error;
          },
          "SLICE"));
  // The folder is checked here, its files (the program's own) when the participant is made.
  app_.add_option("--secure", options_.security_dir,
                  "DDS Security: join with the credentials in DIR/" + options_.program +
                      " (launch_scripts/make_certs.sh; env LEANGUARD_SECURITY_DIR)")
      ->envname("LEANGUARD_SECURITY_DIR")
      ->check(CLI::ExistingDirectory)
      ->type_name("DIR");
  app_.add_option("--log-level", options_.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
}

std::optional<int> NodeCommandLine::parse(int argc, char** argv) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app_.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << app_.get_name() << ": error: " << e.what() << "\n"
              << "Run with --help for the list of flags.\n";
    return 2;
  }
  options_.mode = mode_text_ == "lockstep" ? TimingMode::kLockstep : TimingMode::kRealtime;
  if (!naming_text_.empty()) options_.naming = naming_from(naming_text_);
  if (!serve_vehicles_text_.empty()) {
    std::string error;
    options_.serve_vehicles = config::VehicleSlice::parse(serve_vehicles_text_, error);
  }
  // Only the file chosen here may shape the participant: stop Fast DDS from loading another
  // one behind our back (its environment variable, or a DEFAULT_FASTRTPS_PROFILES.xml in the
  // working directory).
  unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  configure_logging(app_.get_name(), options_.log_level);
  return std::nullopt;
}

void configure_logging(const std::string& program, const std::string& level) {
  auto logger = spdlog::stderr_color_mt(program);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  logger->set_level(spdlog::level::from_str(level));
  spdlog::set_default_logger(logger);
  using eprosima::fastdds::dds::Log;
  Log::SetVerbosity(logger->level() <= spdlog::level::debug ? Log::Warning : Log::Error);
}

}  // namespace leanguard::dds
