#pragma once
// The flags every LeanGuard process shares (docs/system.md "Operations"), parsed with CLI11:
//   --help  --config FILE  --domain N  --dds-profiles FILE  --dds-profile NAME
//   --mode realtime|lockstep  --naming leanguard|ros2  --serve-vehicles SLICE  --log-level LEVEL
//   --secure DIR
// Nodes add their own options to app() before parse(). Bad flags print one clear message
// naming the flag and make the process exit 2.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/common/dds/participant.hpp"

namespace leanguard::dds {

// The name discovery shows for a LeanGuard process, so that tools and other stacks tell the
// processes on a domain apart (docs/operations.md, "Participant names"):
//   leanguard/<program>/vehicles=<set>
// the set "all" for a process that serves whatever vehicles come (road_map, risk_estimator,
// warning_arbiter, the recorder, unless given a slice), else the ids ascending, consecutive ones
// as a range ("1-3,7").
// Within Fast DDS's 255 characters: a set too long to spell ends in ",...".
std::string participant_name(const std::string& program, std::vector<std::uint32_t> vehicle_ids);

struct NodeOptions {
  std::string config_file;  // node parameters (YAML); empty = defaults
  int domain_id = 0;
  std::string dds_profiles_file;
  std::string dds_profile = "localhost";
  TimingMode mode = TimingMode::kRealtime;
  // --naming (or LEANGUARD_NAMING) when given; else the node config's `naming` key decides.
  std::optional<Naming> naming;
  // --serve-vehicles when given; else the node config's `serve_vehicles` key decides.
  std::optional<config::VehicleSlice> serve_vehicles;
  std::string log_level = "info";
  std::string program;       // the process's name, which names its participant
  std::string security_dir;  // DDS Security credentials (make_certs.sh); empty: none

  // The program's name is also its DDS Security identity: its credentials are
  // security_dir/<program>/. `vehicle_ids`: the vehicles the process serves, for its name
  // (participant_name); empty: every vehicle on the domain.
  ParticipantConfig participant_config(const std::vector<std::uint32_t>& vehicle_ids = {}) const {
    return {domain_id,
            dds_profiles_file,
            dds_profile,
            mode,
            naming.value_or(Naming::kLeanGuard),
            participant_name(program, vehicle_ids),
            security_dir,
            program,
            serve_vehicles.value_or(config::VehicleSlice{})};
  }
};

// Where the profiles file is looked for when --dds-profiles is not given:
// FASTRTPS_DEFAULT_PROFILES_FILE, else dds/leanguard_profiles.xml in config::config_dir().
std::string default_profiles_file();

class NodeCommandLine {
 public:
  // default_config: a node config file relative to config::config_dir() that --config defaults to
  // (empty: no default, the node runs on built-in defaults without --config).
  NodeCommandLine(std::string program, std::string description, std::string default_config = "");

  CLI::App& app() { return app_; }

  // Parses argv. Returns an exit code when the process must end now (0 after --help, 2 for
  // bad flags, with the message printed), nothing when it may go on.
  std::optional<int> parse(int argc, char** argv);

  const NodeOptions& options() const { return options_; }

 private:
  CLI::App app_;
  NodeOptions options_;
  std::string mode_text_ = "realtime";
  std::string naming_text_;
  std::string serve_vehicles_text_;
};

// spdlog's level from --log-level; Fast DDS's own log goes to warnings at debug and below.
void configure_logging(const std::string& program, const std::string& level);

}  // namespace leanguard::dds
