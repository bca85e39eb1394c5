// risk_estimator: MODEL.md sections 7-8 per vehicle and state sample (SYSTEM.md). Joins
// VehicleState and RoadPosition (same source_seq) with the RoadHorizon the position names and
// publishes one RiskAssessment per joined state. All logic is in RiskEstimatorCore
// (risk_estimator_core.hpp); this file converts wire types and wires the endpoints.
//   risk_estimator [--config config/nodes/risk_estimator.yaml] [--mode lockstep] ...
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <string>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/risk_estimator/risk_estimator_config.hpp"
#include "components/risk_estimator/risk_estimator_core.hpp"
#include "leanguard_idl/RiskAssessment.h"
#include "leanguard_idl/RoadHorizon.h"
#include "leanguard_idl/RoadPosition.h"
#include "leanguard_idl/VehicleState.h"


// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

namespace re = risk_estimator;

re::Stamp to_stamp(const msg::Stamp& s) {
  return {s.sim_time_s(), s.monotonic_ns(), s.realtime_ns()};
}

re::StateSample to_sample(const msg::VehicleState& s) {
  re::StateSample out;
  out.vehicle_id = s.vehicle_id();
  out.seq = s.header().source_seq();
  // The state's publication stamp, with the simulation time the state itself carries (as the
  // road_map node stamps its answers).
  out.source_stamp = to_stamp(s.header().publish_stamp());
  out.source_stamp.sim_time_s = s.header().source_stamp().sim_time_s();
  out.speed_mps = s.speed_mps();
  out.ax_mps2 = s.ax_mps2();
  out.roll_rad = s.roll_rad();
  out.chest_lean_rad = s.chest_lean_rad();
  out.chest_lean_rate_radps = s.chest_lean_rate_radps();
  out.lateral_speed_mps = s.lateral_speed_mps();
  out.yaw_rate_radps = s.yaw_rate_radps();
  out.ay_mps2 = s.ay_mps2();
  out.roll_rate_radps = s.roll_rate_radps();
  return out;
}

re::PositionSample to_sample(const msg::RoadPosition& p) {
  re::PositionSample out;
  out.vehicle_id = p.vehicle_id();
  out.seq = p.header().source_seq();
  switch (p.status()) {
    case msg::MATCH_ON_MAP:
      out.status = re::MatchStatus::kOnMap;
      break;
    case msg::MATCH_OFF_MAP:
      out.status = re::MatchStatus::kOffMap;
      break;
    default:
      out.status = re::MatchStatus::kNotInitialized;
      break;
  }
  out.s_m = p.s_m();
  out.curvature_1pm = p.curvature_1pm();
  out.dcurvature_ds_1pm2 = p.dcurvature_1pm2();
  out.bank_rad = p.bank_rad();
  out.mu_x_map = p.mu_x_map();
  out.mu_y_map = p.mu_y_map();
  out.horizon_seq = p.horizon_seq();
  return out;
}

void to_input(const msg::RoadHorizon& h, re::HorizonInput& out) {
  out.vehicle_id = h.vehicle_id();
  out.horizon_seq = h.horizon_seq();
  out.first_index = h.first_index();
  out.ds_m = h.ds_m();
  out.road_length_m = h.road_length_m();
  out.samples.resize(h.samples().size());
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    const msg::HorizonSample& in = h.samples()[i];
    out.samples[i] = {in.curvature_1pm(), in.dcurvature_1pm2(), in.bank_rad(), in.mu_x_map(),
                      in.mu_y_map()};
  }
}

msg::RiskStatus to_wire(re::Status s) {
  switch (s) {
    case re::Status::kOk:
      return msg::RISK_OK;
    case re::Status::kNoAdmissibleLean:
      return msg::RISK_NO_ADMISSIBLE_LEAN;
    case re::Status::kInvalidInput:
      break;
  }
  return msg::RISK_INVALID_INPUT;
}

msg::HorizonStatus to_wire(re::HorizonStatus s) {
  switch (s) {
    case re::HorizonStatus::kOk:
      return msg::HORIZON_OK;
    case re::HorizonStatus::kMissing:
      break;
    case re::HorizonStatus::kStale:
      return msg::HORIZON_STALE;
    case re::HorizonStatus::kShort:
      return msg::HORIZON_SHORT;
  }
  return msg::HORIZON_MISSING;
}

void to_message(const re::Assessment& a, msg::RiskAssessment& out) {
  out.vehicle_id(a.vehicle_id);
  auto& header = out.header();
  header.source_seq(a.seq);
  header.source_stamp().sim_time_s(a.source_stamp.sim_time_s);
  header.source_stamp().monotonic_ns(a.source_stamp.monotonic_ns);
  header.source_stamp().realtime_ns(a.source_stamp.realtime_ns);
  header.publish_stamp().sim_time_s(a.source_stamp.sim_time_s);
  out.status(to_wire(a.status));
  out.horizon_status(to_wire(a.horizon_status));
  out.mu_x_map(a.mu_x_map);
  out.mu_y_map(a.mu_y_map);
  out.phi_equ_rad(a.phi_equ_rad);
  out.phi_min_rad(a.phi_min_rad);
  out.phi_max_rad(a.phi_max_rad);
  out.util_equ_front(a.util_equ_front);
  out.util_equ_rear(a.util_equ_rear);
  out.util_now_front(a.util_now_front);
  out.util_now_rear(a.util_now_rear);
  out.margin_rad(a.margin_rad);
  out.exceedance_ahead(a.exceedance_ahead);
  out.exceed_distance_m(a.exceed_distance_m);
  out.exceed_time_s(a.exceed_time_s);
  out.peak_util(a.peak_util);
  out.peak_distance_m(a.peak_distance_m);
  out.safe_speed_mps(a.safe_speed_mps);
  out.required_decel_mps2(a.required_decel_mps2);
}

int run(int argc, char** argv) {
  const std::string default_vehicle = dds::config_dir() + "/vehicles/sport_tourer.yaml";
  std::optional<re::RiskEstimatorNodeConfig> node_config;

  // Without --config the shipped node config applies.
  dds::NodeSpec spec{"risk_estimator",
                     "LeanGuard risk estimator: admissible roll interval and preview",
                     "nodes/risk_estimator.yaml"};
  spec.read_config = [&](config::YamlMap& map) {
    // Vehicles are loaded here, not in the body: a bad file must end the process before the
    // participant exists.
    node_config = re::read_risk_estimator_config(map, default_vehicle);
  };

  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    if (!node_config) node_config = re::default_risk_estimator_config(default_vehicle);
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
    std::uint64_t logged_drops = 0;
    auto last_drop = std::chrono::steady_clock::time_point::min();
    bool degraded = false;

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
    // After every handler: the node's account of what it dropped and whom it tracks.
    const auto account = [&] {
      node.counters.vehicles = static_cast<std::uint32_t>(core.vehicle_count());
      const std::uint64_t dropped = core.drops().total();
      if (dropped == node.counters.samples_dropped.load()) return;
      node.counters.samples_dropped = dropped;
      last_drop = std::chrono::steady_clock::now();
      if (dropped - logged_drops >= 1 && (dropped <= 10 || dropped - logged_drops >= 1000)) {
        const re::DropCounts& d = core.drops();
        spdlog::warn(
            "dropped {} samples so far (invalid state/position/horizon {}/{}/{}, unmatched "
            "stale {}, overflow {}, duplicate {}, too many vehicles {}; last invalid field {})",
            dropped, d.invalid_state, d.invalid_position, d.invalid_horizon, d.unmatched_stale,
            d.unmatched_overflow, d.duplicate, d.too_many_vehicles,
            core.last_invalid_field() ? core.last_invalid_field() : "-");
        logged_drops = dropped;
      }
      if (!degraded) {
        degraded = true;
        node.counters.set_state(health::ProcessState::kDegraded, "dropping input samples");
      }
    };

    node.loop.on_condition(states.data_condition(), [&] {
      states.take_each(
          [&](const msg::VehicleState& s, const auto&) { publish(core.on_state(to_sample(s))); });
      account();
    });
    node.loop.on_condition(positions.data_condition(), [&] {
      positions.take_each([&](const msg::RoadPosition& p, const auto&) {
        publish(core.on_position(to_sample(p)));
      });
      account();
    });
    node.loop.on_condition(horizons.data_condition(), [&] {
      horizons.take_each([&](const msg::RoadHorizon& h, const auto&) {
        to_input(h, horizon_input);
        publish(core.on_horizon(horizon_input));
      });
      account();
    });
    node.loop.on_wake([&] {
      // Back to RUNNING once nothing was dropped for 2 s.
      if (degraded && std::chrono::steady_clock::now() - last_drop > std::chrono::seconds(2)) {
        degraded = false;
        node.counters.set_state(health::ProcessState::kRunning, running_detail);
      }
    });
    node.counters.set_state(health::ProcessState::kRunning, running_detail);
    spdlog::info("assessing with {} ({} override(s)), preview {} m, target {}, split {}",
                 node_config->vehicle_file, node_config->override_files.size(),
                 node_config->core.preview_length_m, node_config->core.options.utilization_target,
                 node_config->core.options.split == risk::LongitudinalSplit::kPaper
                     ? "paper"
                     : "brake_distribution");
    node.loop.run();
    const re::CoreEvents& e = core.events();
    if (e.horizon_wait_forced || e.horizon_unusable) {
      spdlog::warn("{} assessments without their named horizon, {} with an unusable horizon",
                   e.horizon_wait_forced, e.horizon_unusable);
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
