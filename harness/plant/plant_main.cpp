// plant: the simulated vehicle and rider (docs/system.md). Runs one scenario per vehicle (a
// fleet file gives each its own, --scenario the same to every --vehicle-id) with
// scenario::ScenarioStepper, the batch runner's own stepping code, and publishes VehicleState
// (seq 1, 2, ..., stamped with simulation time) and PlantTruth for every output sample;
// RiderWarning feeds the virtual rider's warning reaction, RiderCommand overrides its channels
// while fresh. Timing modes (docs/system.md):
//   realtime  paced on absolute deadlines (clock_nanosleep TIMER_ABSTIME, CLOCK_MONOTONIC),
//             wake-up lateness in loop_jitter_us, late periods in loop_overruns; optional
//             SCHED_FIFO and mlockall, reported when not permitted.
//   lockstep  publish state k, wait (bounded) for the RiderWarning of seq k for every vehicle,
//             feed it to the rider, then step to k+1: deterministic, as fast as the loop allows.
// Ends at the scenario's end (or its first loss-of-control event when the scenario says so),
// exit 0; lockstep timeout exit 1; bad flags, config or scenario exit 2 before anything starts.
// The loops are PlantRunner's (plant_runner.hpp), the topics and clocks PlantNodeIo's
// (plant_node_io.hpp); this file is the recipe.
//   plant [--config config/nodes/plant.yaml] [--scenario FILE] [--vehicle-id N]... [--mode M]
//   plant [--config config/nodes/plant.yaml] --fleet FILE [--mode M]
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <string>

#include "components/common/config/config_dir.hpp"
#include "components/common/dds/node.hpp"
#include "harness/plant/plant_config.hpp"
#include "harness/plant/plant_node_io.hpp"
#include "harness/plant/plant_runner.hpp"
#include "sim/integrator/loss_of_control.hpp"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

// The run's account, per vehicle and of the realtime loop.
void report(const plant::PlantRunner& runner, const health::HealthCounters& counters,
            double wall_s) {
  for (const plant::PlantVehicle& v : runner.vehicles()) {
    const scenario::ScenarioStepper& s = *v.stepper;
    spdlog::info(
        "vehicle {}: {} states, {:.3f} s simulated in {:.3f} s wall ({:.0f} steps/s){}{}{}", v.id,
        s.index() + 1, s.time_s(), wall_s,
        wall_s > 0 ? static_cast<double>(s.index() + 1) / wall_s : 0.0,
        s.first_event() ? ", first event: " : ", no loss of control",
        s.first_event() ? integrator::describe(*s.first_event()) : "",
        v.external.overridden_samples() > 0
            ? ", " + std::to_string(v.external.overridden_samples()) + " samples overridden"
            : "");
  }
  const auto jitter = counters.loop_jitter_us.summary();
  if (jitter.count > 0) {
    spdlog::info("loop jitter p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us; {} overruns", jitter.p50,
                 jitter.p99, jitter.max, counters.loop_overruns.load());
  }
  if (runner.unpublished_samples() > 0) {
    spdlog::info("{} samples not published: stepped through after overruns, the newest due one "
                 "published instead",
                 runner.unpublished_samples());
  }
}

int run(int argc, char** argv) {
  plant::PlantFlags flags;
  std::optional<plant::PlantNodeConfig> config;
  std::optional<scenario::Fleet> fleet;

  dds::NodeSpec spec{"plant", "LeanGuard plant: DIP vehicle-rider simulation on CVODE",
                     "nodes/plant.yaml"};
  spec.add_options = [&](CLI::App& app) { flags.add_to(app); };
  spec.read_config = [&](config::YamlMap& map) { config = plant::read_plant_config(map, flags); };
  spec.vehicle_ids = [&] {
    // --config "": no node config file, the defaults under the flags.
    if (!config) config = plant::default_plant_config(flags, config::config_dir());
    // Loaded here, not in the body: a bad scenario or fleet must end the process before the
    // participant exists.
    fleet = plant::load_configured_fleet(*config);
    return fleet->vehicle_ids();
  };

  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    const bool lockstep = node.options.mode == dds::TimingMode::kLockstep;
    plant::PlantNodeIo io(node);
    plant::PlantRunner runner(*fleet, io, node.counters);
    std::string running_detail =
        (config->fleet_file.empty() ? "scenario " : "fleet ") + fleet->name;
    if (!lockstep) {
      const std::string realtime = plant::setup_realtime(*config);
      if (!realtime.empty()) {
        spdlog::info("realtime: {}", realtime);
        running_detail += "; " + realtime;
      }
    }
    if (auto code = io.wait_to_start(*config, lockstep)) return *code;
    node.counters.set_state(health::ProcessState::kRunning, running_detail);
    spdlog::info("{} '{}': {} vehicle(s), {} s at {} Hz, {} mode, incarnation {:#x}",
                 config->fleet_file.empty() ? "scenario" : "fleet", fleet->name,
                 fleet->vehicles.size(), fleet->longest_duration_s(), fleet->output_rate_hz,
                 lockstep ? "lockstep" : "realtime", io.incarnation());
    const auto wall_start = std::chrono::steady_clock::now();
    const plant::RunEnd end =
        lockstep ? runner.run_lockstep(config->lockstep_timeout_s) : runner.run_realtime();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (end == plant::RunEnd::kStopped) {  // a realtime ride cut short: its account so far
      report(runner, node.counters, wall_s);
      return 0;
    }
    if (end == plant::RunEnd::kLockstepTimeout) {
      spdlog::error("lockstep: no RiderWarning for {} within {} s; stopping", runner.pending(),
                    config->lockstep_timeout_s);
      return 1;
    }
    io.flush();
    report(runner, node.counters, wall_s);
    if (io.write_failures()) {
      spdlog::warn("{} writes were refused by Fast DDS", io.write_failures());
    }
    node.counters.set_state(health::ProcessState::kStopping, "scenario finished");
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
