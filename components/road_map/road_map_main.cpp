// road_map: the map ECU (docs/system.md). Subscribes VehicleState (every vehicle); answers every
// valid state with a RoadPosition (same source_seq) and publishes a RoadHorizon per vehicle at
// the first match and whenever the vehicle has used up half of its last one. All logic is in
// RoadMapCore (road_map_core.hpp); this file converts wire types and wires the endpoints.
//   road_map [--config config/nodes/road_map.yaml] [--road FILE] [--mode lockstep] ...
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/drop_counter.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/road_map/road_map_config.hpp"
#include "components/road_map/road_map_core.hpp"
#include "components/road_map/road_map_wire.hpp"
#include "leanguard_idl/RoadHorizon.h"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

constexpr std::size_t max_horizon_samples = msg::HORIZON_MAX_SAMPLES;

using road_map::to_message;
using road_map::to_sample;

int run(int argc, char** argv) {
  std::string road_override;
  std::string route_override;
  road_map::RoadMapNodeConfig node_config;
  std::shared_ptr<const road::Road> road;

  dds::NodeSpec spec{"road_map", "LeanGuard road map: map matching and road horizon",
                     "nodes/road_map.yaml"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--road", road_override,
                   "road file (LeanGuard YAML or OpenDRIVE .xodr); overrides the config's "
                   "road_file")
        ->check(CLI::ExistingFile);
    app.add_option("--route", route_override,
                   "OpenDRIVE route file (start road and lane, choices at junctions); overrides "
                   "the config's route, road_ids and lane_id")
        ->check(CLI::ExistingFile);
  };
  spec.read_config = [&](config::YamlMap& map) {
    node_config =
        road_map::read_road_map_config(map, road_override, max_horizon_samples, route_override);
    // Loaded here, not in the body: a bad road must end the process before the participant
    // exists.
    road = road_map::load_configured_road(node_config);
  };

  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    road_map::CoreConfig core_config;
    core_config.horizon = node_config.horizon;
    core_config.vehicles = node_config.vehicles;
    road_map::RoadMapCore core(road, core_config);

    dds::Reader<msg::VehicleState> states(node.participant, &node.counters);
    dds::Writer<msg::RoadPosition> positions(node.participant, &node.counters);
    dds::Writer<msg::RoadHorizon> horizons(node.participant, &node.counters);
    msg::RoadPosition position;
    msg::RoadHorizon horizon;

    const std::string running_detail = "road '" + road->name() + "' (" +
                                       std::to_string(static_cast<long>(road->length_m())) + " m)";
    std::uint64_t write_failures = 0;
    dds::DropCounter drops(node.counters, "dropping invalid or stale VehicleState samples");
    drops.watch_refused([&] { return states.undecodable(); }, "undecodable VehicleState samples");
    drops.attach(node.loop);

    node.loop.on_data(states, [&] {
      states.take_each([&](const msg::VehicleState& state, const auto&) {
        const road_map::StepResult step = core.process(to_sample(state), dds::monotonic_ns());
        if (!step.accepted()) {
          drops.drop([&] {
            return fmt::format("state vehicle {} seq {} (incarnation {:#x}): {} in {}",
                               state.vehicle_id(), state.header().source_seq(),
                               state.header().source_incarnation(),
                               road_map::to_string(step.dropped), step.invalid_field);
          });
          return;
        }
        // The horizon first: a position never names a horizon that was not written yet.
        if (step.horizon) {
          to_message(*step.horizon, state, horizon);
          if (!horizons.write(horizon)) ++write_failures;
        }
        to_message(step.position, state, position);
        if (!positions.write(position)) ++write_failures;
        node.counters.latency_us.record(
            static_cast<double>(dds::monotonic_ns() -
                                state.header().publish_stamp().monotonic_ns()) *
            1e-3);
      });
      node.counters.vehicles = static_cast<std::uint32_t>(core.vehicle_count());
      node.loop.wake_by(core.expiry_after_input_ns(dds::monotonic_ns()));
    });
    // Woken when a vehicle's idle expiry is due; otherwise asleep.
    node.loop.on_wake([&] {
      if (core.expire_idle(dds::monotonic_ns()) > 0)
        node.counters.vehicles = static_cast<std::uint32_t>(core.vehicle_count());
      return core.next_expiry_ns();
    });
    node.counters.set_state(health::ProcessState::kRunning, running_detail);
    spdlog::info("serving {} with horizon ds {} m, length {} m", running_detail,
                 node_config.horizon.ds_m, node_config.horizon.length_m);
    node.loop.run();
    if (write_failures) spdlog::warn("{} writes were refused by Fast DDS", write_failures);
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
