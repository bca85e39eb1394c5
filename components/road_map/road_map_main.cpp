// road_map: the map ECU (SYSTEM.md). Subscribes VehicleState (every vehicle); answers every
// valid state with a RoadPosition (same source_seq) and publishes a RoadHorizon per vehicle at
// the first match and whenever the vehicle has used up half of its last one. All logic is in
// RoadMapCore (road_map_core.hpp); this file converts wire types and wires the endpoints.
//   road_map [--config config/nodes/road_map.yaml] [--road FILE] [--mode lockstep] ...
#include <spdlog/spdlog.h>

#include <chrono>
#include <memory>
#include <string>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/road_map/road_map_config.hpp"
#include "components/road_map/road_map_core.hpp"
#include "leanguard_idl/RoadHorizon.h"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

constexpr std::size_t max_horizon_samples = msg::HORIZON_MAX_SAMPLES;

road_map::StateSample to_sample(const msg::VehicleState& s) {
  road_map::StateSample out;
  out.vehicle_id = s.vehicle_id();
  out.seq = s.header().source_seq();
  out.sim_time_s = s.header().source_stamp().sim_time_s();
  out.x_m = s.x_m();
  out.y_m = s.y_m();
  out.yaw_rad = s.yaw_rad();
  out.speed_mps = s.speed_mps();
  out.lateral_speed_mps = s.lateral_speed_mps();
  out.yaw_rate_radps = s.yaw_rate_radps();
  out.ax_mps2 = s.ax_mps2();
  out.ay_mps2 = s.ay_mps2();
  out.roll_rad = s.roll_rad();
  out.roll_rate_radps = s.roll_rate_radps();
  out.chest_lean_rad = s.chest_lean_rad();
  out.chest_lean_rate_radps = s.chest_lean_rate_radps();
  out.steer_rad = s.steer_rad();
  return out;
}

// Provenance of every answer: the state's sequence number, its publication stamp as our
// source stamp (with the simulation time the state itself carries), our own sim time alike.
void fill_header(const msg::VehicleState& state, msg::SampleHeader& header) {
  header.source_seq(state.header().source_seq());
  header.source_stamp(state.header().publish_stamp());
  header.source_stamp().sim_time_s(state.header().source_stamp().sim_time_s());
  header.publish_stamp().sim_time_s(state.header().source_stamp().sim_time_s());
}

void to_message(const road_map::PositionResult& p, const msg::VehicleState& state,
                msg::RoadPosition& out) {
  out.vehicle_id(p.vehicle_id);
  fill_header(state, out.header());
  out.status(p.on_map ? msg::MATCH_ON_MAP : msg::MATCH_OFF_MAP);
  out.s_m(p.s_m);
  out.lateral_offset_m(p.lateral_offset_m);
  out.heading_error_rad(p.heading_error_rad);
  out.curvature_1pm(p.curvature_1pm);
  out.dcurvature_1pm2(p.dcurvature_ds_1pm2);
  out.bank_rad(p.bank_rad);
  out.grade_rad(p.grade_rad);
  out.mu_x_map(p.mu_x);
  out.mu_y_map(p.mu_y);
  out.speed_limit_mps(p.speed_limit_mps);
  out.road_width_m(p.width_m);
  out.horizon_seq(p.horizon_seq);
}

void to_message(const road_map::HorizonResult& h, const msg::VehicleState& state,
                msg::RoadHorizon& out) {
  out.vehicle_id(h.vehicle_id);
  fill_header(state, out.header());
  out.horizon_seq(h.horizon_seq);
  out.first_index(h.horizon.first_index);
  out.ds_m(h.horizon.ds_m);
  out.road_length_m(h.road_length_m);
  auto& samples = out.samples();
  samples.resize(h.horizon.samples.size());  // keeps its capacity between horizons
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const road::HorizonSample& in = h.horizon.samples[i];
    msg::HorizonSample& o = samples[i];
    o.curvature_1pm(in.curvature_1pm);
    o.dcurvature_1pm2(in.dcurvature_ds_1pm2);
    o.bank_rad(in.bank_rad);
    o.grade_rad(in.grade_rad);
    o.mu_x_map(in.mu_x);
    o.mu_y_map(in.mu_y);
    o.speed_limit_mps(in.speed_limit_mps);
    o.road_width_m(in.width_m);
  }
}

int run(int argc, char** argv) {
  std::string road_override;
  road_map::RoadMapNodeConfig node_config;
  std::shared_ptr<const road::Road> road;

  dds::NodeSpec spec{"road_map", "LeanGuard road map: map matching and road horizon",
                     "nodes/road_map.yaml"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--road", road_override,
                   "road file (LeanGuard YAML or OpenDRIVE .xodr); overrides the config's "
                   "road_file")
        ->check(CLI::ExistingFile);
  };
  spec.read_config = [&](config::YamlMap& map) {
    node_config = road_map::read_road_map_config(map, road_override, max_horizon_samples);
    // Loaded here, not in the body: a bad road must end the process before the participant
    // exists.
    road = road_map::load_configured_road(node_config);
  };

  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    road_map::CoreConfig core_config;
    core_config.horizon = node_config.horizon;
    road_map::RoadMapCore core(road, core_config);

    dds::Reader<msg::VehicleState> states(node.participant, &node.counters);
    dds::Writer<msg::RoadPosition> positions(node.participant, &node.counters);
    dds::Writer<msg::RoadHorizon> horizons(node.participant, &node.counters);
    msg::RoadPosition position;
    msg::RoadHorizon horizon;

    const std::string running_detail = "road '" + road->name() + "' (" +
                                       std::to_string(static_cast<long>(road->length_m())) + " m)";
    std::uint64_t write_failures = 0;
    auto last_drop = std::chrono::steady_clock::time_point::min();
    bool degraded = false;

    node.loop.on_condition(states.data_condition(), [&] {
      states.take_each([&](const msg::VehicleState& state, const auto&) {
        const road_map::StepResult step = core.process(to_sample(state));
        if (!step.accepted()) {
          const auto dropped = ++node.counters.samples_dropped;
          if (dropped <= 10 || dropped % 1000 == 0) {
            spdlog::warn("dropped state vehicle {} seq {}: {} in {} ({} dropped so far)",
                         state.vehicle_id(), state.header().source_seq(),
                         road_map::to_string(step.dropped), step.invalid_field, dropped);
          }
          last_drop = std::chrono::steady_clock::now();
          if (!degraded) {
            degraded = true;
            node.counters.set_state(health::ProcessState::kDegraded,
                                    "dropping invalid VehicleState samples");
          }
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
    });
    node.loop.on_wake([&] {
      // Back to RUNNING once no invalid sample came for 2 s.
      if (degraded && std::chrono::steady_clock::now() - last_drop > std::chrono::seconds(2)) {
        degraded = false;
        node.counters.set_state(health::ProcessState::kRunning, running_detail);
      }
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
