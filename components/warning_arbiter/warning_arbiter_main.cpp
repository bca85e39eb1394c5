// warning_arbiter: docs/model.md section 9 plus hysteresis and input supervision (docs/system.md,
// docs/arbiter.md). Subscribes RiskAssessment (every vehicle); publishes RiderWarning per
// vehicle: in lockstep mode one decision per assessment (the plant waits for the warning of
// its step), in realtime mode on change and a heartbeat per vehicle every heartbeat_period_s;
// in both UNAVAILABLE as soon as a vehicle's inputs stop. All logic is in
// WarningArbiterCore (warning_arbiter_core.hpp); this file is the recipe: participant from the
// profile, the two topics, the loop, a clean stop.
//   warning_arbiter [--config config/nodes/warning_arbiter.yaml] [--mode lockstep]
//                   [--latency-log FILE [--latency-log-capacity N]] ...
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "components/arbiter/arbiter.hpp"
#include "components/arbiter/arbiter_config.hpp"
#include "components/common/dds/clock.hpp"
#include "components/common/dds/drop_counter.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/dds/peer_health.hpp"
#include "components/warning_arbiter/latency_log.hpp"
#include "components/warning_arbiter/warning_arbiter_core.hpp"
#include "leanguard_idl/VehicleState.h"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

int run(int argc, char** argv) {
  warning_arbiter::NodeConfig node_config;
  std::string latency_log_file;
  std::size_t latency_log_capacity = 1u << 20;  // 87 min at 200 Hz, 32 MiB

  // Without --config the shipped node config applies (and through it config/risk.yaml).
  dds::NodeSpec spec{"warning_arbiter", "LeanGuard warning arbiter: rider warning levels",
                     "nodes/warning_arbiter.yaml"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--latency-log", latency_log_file,
                   "write every decision's latency to FILE at a clean stop, CSV "
                   "vehicle_id,source_seq,latency_ns,risk_to_decision_ns: the decision's stamp "
                   "(CLOCK_MONOTONIC, taken after deciding, before the write; the "
                   "RiderWarning's publish_stamp when published) minus the VehicleState's "
                   "publish stamp (source_stamp), and minus the RiskAssessment's; one "
                   "row per assessment, published or not (realtime publishes on change). Kept "
                   "in memory during the run (no I/O per decision)")
        ->check(CLI::Validator(
            [](std::string& path) -> std::string {
              const auto dir = std::filesystem::path(path).parent_path();
              if (path.empty() || std::filesystem::is_directory(path))
                return "'" + path + "' is not a file name";
              if (!dir.empty() && !std::filesystem::is_directory(dir))
                return "no such directory: " + dir.string();
              return {};
            },
            "FILE"));
    app.add_option("--latency-log-capacity", latency_log_capacity,
                   "decisions --latency-log keeps (reserved up front, 32 bytes each); later "
                   "ones are counted, not logged")
        ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 28))
        ->capture_default_str();
  };
  spec.read_config = [&](config::YamlMap& map) {
    node_config = warning_arbiter::read_node_config(map);
  };

  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    const bool lockstep = node.options.mode == dds::TimingMode::kLockstep;
    warning_arbiter::WarningArbiterCore core(warning_arbiter::core_config(node_config, lockstep));

    dds::Reader<msg::RiskAssessment> assessments(node.participant, &node.counters);
    dds::Writer<msg::RiderWarning> warnings(node.participant, &node.counters);
    std::uint64_t write_failures = 0;
    std::unique_ptr<warning_arbiter::LatencyLog> latency_log;
    if (!latency_log_file.empty())
      latency_log =
          std::make_unique<warning_arbiter::LatencyLog>(latency_log_file, latency_log_capacity);

    // Writes what the core returns, in its order; supervision's changes are logged.
    const auto write = [&](warning_arbiter::Publication& p) {
      if (p.kind == warning_arbiter::PublicationKind::kChange) {
        spdlog::warn("vehicle {}: {} ({}) at sim time {:.3f} s", p.warning.vehicle_id,
                     arbiter::to_string(p.warning.level), arbiter::to_string(p.warning.reason),
                     p.warning.level_since_s);
      }
      if (!warnings.write(p.message)) ++write_failures;
    };

    dds::DropCounter drops(node.counters, "dropping invalid or implausible RiskAssessment samples");
    drops.watch_refused([&] { return assessments.undecodable(); },
                        "undecodable RiskAssessment samples");
    drops.attach(node.loop);

    // The node's health tells what its warnings tell: DEGRADED while any vehicle's is
    // UNAVAILABLE, naming them (one cause of health's; dropped samples and lost peers are
    // others). Told after each wake-up, and by the data handlers when the count changed.
    const std::string kUnavailableCause = "vehicles unavailable";
    std::size_t reported_unavailable = 0;
    const auto report_unavailable = [&] {
      reported_unavailable = core.unavailable_count();
      const std::string unavailable = core.unavailable_summary();
      if (!unavailable.empty()) {
        node.counters.set_degraded_cause(kUnavailableCause, unavailable);
      } else {
        node.counters.clear_degraded_cause(kUnavailableCause);
      }
    };

    warning_arbiter::AssessmentOutcome outcome;
    node.loop.on_data(assessments, [&] {
      assessments.take_each([&](const msg::RiskAssessment& in, const auto&) {
        const std::int64_t now_ns = dds::monotonic_ns();
        core.on_assessment(in, now_ns, outcome);
        node.loop.wake_by(core.earliest_due_after_input_ns(now_ns));
        if (outcome.dropped()) {
          drops.drop([&] {
            return fmt::format("assessment vehicle {} seq {} (incarnation {:#x}): {} in {}",
                               in.vehicle_id(), in.header().source_seq(),
                               in.header().source_incarnation(), outcome.invalid_reason,
                               outcome.invalid_field);
          });
          for (warning_arbiter::Publication& p : outcome.publications) write(p);
          return;
        }
        for (warning_arbiter::Publication& p : outcome.publications) write(p);
        // Latency ends at the decision's publish stamp (the Writer stamps it just before
        // write(), as bare_chain's arbiter stage does), or, for a decision realtime does not
        // publish, at the same point: after deciding, where the write would start.
        const std::int64_t decided_ns =
            outcome.decision_published()
                ? outcome.publications.front().message.header().publish_stamp().monotonic_ns()
                : dds::monotonic_ns();
        const std::int64_t latency_ns = decided_ns - in.header().source_stamp().monotonic_ns();
        node.counters.latency_us.record(static_cast<double>(latency_ns) * 1e-3);
        if (latency_log) {
          latency_log->record(in.vehicle_id(), in.header().source_seq(), latency_ns,
                              decided_ns - in.header().publish_stamp().monotonic_ns());
        }
      });
      node.counters.vehicles = static_cast<std::uint32_t>(core.vehicle_count());
      if (core.unavailable_count() != reported_unavailable) report_unavailable();
    });

    // report_unserved_vehicles (realtime): the states say which vehicles exist, so that one no
    // risk_estimator serves is told UNAVAILABLE instead of never hearing a warning.
    std::unique_ptr<dds::Reader<msg::VehicleState>> states;
    std::vector<warning_arbiter::Publication> evicted;
    if (node_config.report_unserved_vehicles && !lockstep) {
      states = std::make_unique<dds::Reader<msg::VehicleState>>(node.participant, &node.counters);
      node.loop.on_data(*states, [&] {
        states->take_each([&](const msg::VehicleState& in, const auto&) {
          const std::int64_t now_ns = dds::monotonic_ns();
          core.on_state(in.vehicle_id(), in.header(), now_ns, evicted);
          node.loop.wake_by(core.earliest_due_after_input_ns(now_ns));
          for (warning_arbiter::Publication& p : evicted) write(p);
        });
        if (core.unavailable_count() != reported_unavailable) report_unavailable();
      });
    }

    // Supervision of the processes upstream, on the health topic's liveliness: a LOST one with
    // none of its name serving in its place is a cause of DEGRADED until one is heard again.
    // Health samples are handled as they come (on_data, not in the loop's thread), so that
    // the peers' 2 Hz each do not wake the loop; a writer that goes does.
    dds::PeerHealth peers(node.participant, &node.counters, "warning_arbiter",
                          [&] { node.loop.wake_now(); });
    const auto supervised = [&](const std::string& component) {
      const auto& names = node_config.supervised_components;
      return std::find(names.begin(), names.end(), component) != names.end();
    };
    const auto lost_cause = [](const std::string& component) { return "lost " + component; };
    node.loop.on_data(peers.reader(), [&] {
      peers.take([&](const msg::ComponentHealth& h) {
        const std::string component = h.component_name().to_string();
        if (!supervised(component) || h.state() == msg::HEALTH_STOPPING) return;
        const std::string cause = lost_cause(component);
        if (!node.counters.has_degraded_cause(cause)) return;
        node.counters.clear_degraded_cause(cause);
        spdlog::info("{} (pid {}) serves again", component, h.pid());
      });
    });
    const auto supervise_peers = [&] {
      for (const dds::PeerHealth::Gone& gone : peers.take_gone()) {
        const msg::ComponentHealth& h = gone.last;
        const std::string component = h.component_name().to_string();
        if (!gone.lost || !supervised(component)) continue;
        if (peers.serving(component, h.pid())) {
          spdlog::info("{} (pid {}) LOST after {:.1f} s of silence; another serves in its place",
                       component, h.pid(), gone.silent_s);
          continue;
        }
        const std::string text = fmt::format("{} (pid {}) LOST: silent for {:.1f} s", component,
                                             h.pid(), gone.silent_s);
        spdlog::warn("{}", text);
        node.counters.set_degraded_cause(lost_cause(component), text);
      }
    };
    std::vector<warning_arbiter::Publication> periodic;
    // Woken when a heartbeat or deadline is due (core.next_due_ns), an input made one due
    // sooner, a peer's health writer went, or the drop latch ends; otherwise asleep.
    node.loop.on_wake([&] {
      core.on_tick(dds::monotonic_ns(), periodic);
      for (warning_arbiter::Publication& p : periodic) write(p);
      node.counters.vehicles = static_cast<std::uint32_t>(core.vehicle_count());
      report_unavailable();
      supervise_peers();
      return core.next_due_ns();
    });

    if (!dds::wait_for_upstream(node.loop, std::chrono::seconds(10), assessments))
      spdlog::warn("no RiskAssessment writer matched after 10 s; running anyway");
    node.counters.set_state(health::ProcessState::kRunning, "deciding");
    const auto level_text = [](const arbiter::LevelThresholds& l) {
      return fmt::format("now {} / exceedance {} s / envelope {} s {} m/s2 at {}", l.utilization,
                         l.exceedance_time_s, l.reaction_time_s, l.deceleration_mps2,
                         l.hazard_utilization);
    };
    const arbiter::ArbiterNodeConfig& a = node_config.arbiter;
    spdlog::info(
        "thresholds {} (LOW {}; MEDIUM {}; STRONG {}), "
        "hold {} s, min on {} s, heartbeat {} s, deadlines risk {} s state {} s, "
        "{} vehicles at most, idle expiry {} s",
        a.thresholds_file.empty() ? "built-in" : a.thresholds_file,
        level_text(a.arbiter.thresholds.low), level_text(a.arbiter.thresholds.medium),
        level_text(a.arbiter.thresholds.strong), a.arbiter.thresholds.hold_s,
        a.arbiter.thresholds.min_on_time_s, a.heartbeat_period_s,
        a.arbiter.supervision.risk_deadline_s, a.arbiter.supervision.state_deadline_s,
        node_config.vehicles.max_vehicles, node_config.vehicles.idle_expiry_s);
    node.loop.run();
    if (write_failures) spdlog::warn("{} writes were refused by Fast DDS", write_failures);
    if (latency_log && !latency_log->write()) return 1;
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
