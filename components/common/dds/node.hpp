#pragma once
// The frame every LeanGuard node main runs in, so that each main reads as a recipe of its own
// endpoints and handlers:
//   signals blocked -> flags parsed -> node config read (before anything starts) ->
//   participant from the validated profile -> health at 2 Hz -> the node's body -> clean stop.
// Exit codes: 0 after a clean stop (SIGINT/SIGTERM), the body's own code when it ends by
// itself, 2 for bad flags,
// config files or DDS profiles (nothing was started), 1 for a failure while running.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "components/common/config/yaml_reader.hpp"
#include "components/common/dds/event_loop.hpp"
#include "components/common/dds/node_command_line.hpp"
#include "components/common/dds/participant.hpp"
#include "components/common/health/health_counters.hpp"

namespace leanguard::dds {

struct NodeSpec {
  std::string name;         // process kind, also the health topic's component_name
  std::string description;  // first line of --help
  // The node's shipped config, relative to config/ ("nodes/road_map.yaml"), which --config
  // defaults to; empty when the node has no config file of its own.
  std::string default_config = "";
  // Adds the node's own flags.
  std::function<void(CLI::App&)> add_options = [](CLI::App&) {};
  // Reads the node's own keys of its --config file (the common ones are read already); throw
  // config::ConfigError, or call map.fail_at(), for bad values.
  std::function<void(config::YamlMap&)> read_config = [](config::YamlMap&) {};
  // The vehicles the node serves, for its participant's name (participant_name); called after
  // read_config (or without it, for --config ""). Empty: every vehicle that comes.
  std::function<std::vector<std::uint32_t>()> vehicle_ids = [] {
    return std::vector<std::uint32_t>{};
  };
};

struct NodeContext {
  const NodeOptions& options;
  Participant& participant;
  health::HealthCounters& counters;
  EventLoop& loop;  // stopped by SIGINT/SIGTERM
};

// Waits until each reader has a matched writer, at most `timeout` or until a stop request; true
// when all matched. For a node's inputs from other LeanGuard nodes (not the plant, which starts
// last): reporting RUNNING only after them means a run started on the health topic's word does
// not lose its first samples to endpoints still being discovered (a horizon that arrives after
// the positions naming it, for example).
template <class... Readers>
bool wait_for_upstream(const EventLoop& loop, std::chrono::milliseconds timeout,
                       Readers&... readers) {
  // Each reader's own matched-status wait, in slices, so that a stop request is seen too.
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  constexpr std::chrono::milliseconds kSlice(100);
  for (;;) {
    if ((readers.wait_for_writers(1, kSlice) && ...)) return true;
    if (loop.stop_requested() || std::chrono::steady_clock::now() >= deadline) return false;
  }
}

// `body` sets up the node's endpoints and handlers, runs node.loop and returns the exit code
// for a run that ended by itself (0: success).
int run_node(int argc, char** argv, const NodeSpec& spec,
             const std::function<int(NodeContext&)>& body);

}  // namespace leanguard::dds
