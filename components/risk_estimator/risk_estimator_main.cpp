// risk_estimator: docs/model.md sections 7-8 per vehicle and state sample (docs/system.md). Joins
// VehicleState and RoadPosition (same source_seq) with the RoadHorizon the position names and
// publishes one RiskAssessment per joined state. All logic is in RiskEstimatorCore
// (risk_estimator_core.hpp); this file converts wire types and wires the endpoints.
//   risk_estimator [--config config/nodes/risk_estimator.yaml] [--vehicle FILE] [--mode M] ...
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <string>

#include "components/common/config/config_dir.hpp"
#include "components/common/dds/clock.hpp"
#include "components/common/dds/drop_counter.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/risk_estimator/risk_estimator_config.hpp"
#include "components/risk_estimator/risk_estimator_core.hpp"
#include "components/risk_estimator/risk_estimator_wire.hpp"
#include "leanguard_idl/RiskAssessment.h"
#include "leanguard_idl/RoadHorizon.h"
#include "leanguard_idl/RoadPosition.h"
#include "leanguard_idl/VehicleState.h"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

namespace re = risk_estimator;

using re::to_input;
using re::to_message;
using re::to_sample;

int run(int argc, char** argv) {
  const std::string default_vehicle = config::config_dir() + "/vehicles/sport_tourer.yaml";
  std::optional<re::RiskEstimatorNodeConfig> node_config;
  std::string vehicle_override;

  // Without --config the shipped node config applies.
  dds::NodeSpec spec{"risk_estimator",
                     "LeanGuard risk estimator: admissible roll interval and preview",
                     "nodes/risk_estimator.yaml"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--vehicle", vehicle_override,
                   "vehicle parameters file (config/vehicles/*.yaml); overrides the config's "
                   "vehicle_file")
        ->check(CLI::ExistingFile);
  };
  spec.read_config = [&](config::YamlMap& map) {
    // Vehicles are loaded here, not in the body: a bad file must end the process before the
    // participant exists.
    node_config = re::read_risk_estimator_config(map, default_vehicle, vehicle_override);
  };

  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    if (!node_config) {  // --config "": no node config file
      node_config = re::default_risk_estimator_config(vehicle_override.empty() ? default_vehicle
                                                                               : vehicle_override);
    }
    re::RiskEstimatorCore core(node_config->core);

    dds::Reader<msg::VehicleState> states(node.participant, &node.counters);
    dds::Reader<msg::RoadPosition> positions(node.participant, &node.counters);
    dds::Reader<msg::RoadHorizon> horizons(node.participant, &node.counters);
    dds::Writer<msg::RiskAssessment> assessments(node.participant, &node.counters);
    msg::RiskAssessment message;
    re::HorizonInput horizon_input;

    const std::string running_detail =
        "vehicle " + node_config->core.vehicle->parameters().name + ", preview " +
        std::to_string(static_cast<long>(node_config->core.preview_length_m)) + " m";
    std::uint64_t write_failures = 0;
    dds::DropCounter drops(node.counters, "dropping input samples");
    drops.watch_refused([&] { return states.undecodable(); }, "undecodable VehicleState samples");
    drops.watch_refused([&] { return positions.undecodable(); },
                        "undecodable RoadPosition samples");
    drops.watch_refused([&] { return horizons.undecodable(); }, "undecodable RoadHorizon samples");
    drops.attach(node.loop);

    const auto publish = [&](const std::vector<re::Assessment>& out) {
      for (const re::Assessment& a : out) {
        to_message(a, message);
        if (!assessments.write(message)) {
          ++write_failures;
          continue;
        }
        node.counters.latency_us.record(
            static_cast<double>(message.header().publish_stamp().monotonic_ns() -
                                a.source_stamp.monotonic_ns) *
            1e-3);
      }
    };
    // After every handler: the node's account of what it dropped and whom it tracks, and when
    // the vehicles it took inputs of expire.
    const auto account = [&] {
      node.counters.vehicles = static_cast<std::uint32_t>(core.vehicle_count());
      node.loop.wake_by(core.expiry_after_input_ns(dds::monotonic_ns()));
      drops.count_total(core.drops().total(), [&] {
        const re::DropCounts& d = core.drops();
        return fmt::format(
            "input samples (invalid state/position/horizon {}/{}/{}, unmatched stale {}, "
            "overflow {}, duplicate {}, implausible seq {}; last invalid field {})",
            d.invalid_state, d.invalid_position, d.invalid_horizon, d.unmatched_stale,
            d.unmatched_overflow, d.duplicate, d.implausible_seq,
            core.last_invalid_field() ? core.last_invalid_field() : "-");
      });
    };

    node.loop.on_data(states, [&] {
      states.take_each([&](const msg::VehicleState& s, const auto&) {
        publish(core.on_state(to_sample(s), dds::monotonic_ns()));
      });
      account();
    });
    node.loop.on_data(positions, [&] {
      positions.take_each([&](const msg::RoadPosition& p, const auto&) {
        publish(core.on_position(to_sample(p), dds::monotonic_ns()));
      });
      account();
    });
    node.loop.on_data(horizons, [&] {
      horizons.take_each([&](const msg::RoadHorizon& h, const auto&) {
        to_input(h, horizon_input);
        publish(core.on_horizon(horizon_input, dds::monotonic_ns()));
      });
      account();
    });
    // Woken when a vehicle's idle expiry is due; otherwise asleep.
    node.loop.on_wake([&] {
      if (core.expire_idle(dds::monotonic_ns()) > 0) account();
      return core.next_expiry_ns();
    });
    if (!dds::wait_for_upstream(node.loop, std::chrono::seconds(10), positions, horizons))
      spdlog::warn("no RoadPosition and RoadHorizon writers matched after 10 s; running anyway");
    node.counters.set_state(health::ProcessState::kRunning, running_detail);
    spdlog::info("assessing with {} ({} override(s)), preview {} m, target {}, levels {}, split {}",
                 node_config->vehicle_file, node_config->override_files.size(),
                 node_config->core.preview_length_m, node_config->core.options.utilization_target,
                 node_config->thresholds_file.empty() ? "built-in" : node_config->thresholds_file,
                 node_config->core.options.split == risk::LongitudinalSplit::kPaper
                     ? "paper"
                     : "brake_distribution");
    node.loop.run();
    const re::CoreEvents& e = core.events();
    if (e.horizon_wait_forced || e.horizon_unusable) {
      spdlog::warn("{} assessments without their named horizon, {} with an unusable horizon",
                   e.horizon_wait_forced, e.horizon_unusable);
    }
    if (e.join_restarts || core.evictions() || core.expirations()) {
      spdlog::info("{} join restarts (new writer incarnations), {} vehicles evicted, {} expired",
                   e.join_restarts, core.evictions(), core.expirations());
    }
    if (write_failures) spdlog::warn("{} writes were refused by Fast DDS", write_failures);
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
