// plant: the simulated vehicle and rider (docs/system.md). Runs one scenario per vehicle with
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
//   plant [--config config/nodes/plant.yaml] [--scenario FILE] [--vehicle-id N]... [--mode M]
#include <pthread.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "harness/plant/plant_config.hpp"
#include "harness/plant/plant_core.hpp"
#include "harness/plant/plant_wire.hpp"
#include "sim/scenario/scenario_stepper.hpp"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

using std::chrono::milliseconds;

// Waits are sliced so that a stop request (SIGTERM) is seen within this.
constexpr auto kStopPoll = milliseconds(50);

struct Vehicle {
  std::uint32_t id = 0;
  std::unique_ptr<scenario::ScenarioStepper> stepper;
  plant::ExternalRider external;
  bool finished = false;
};

// Realtime extras: reported, never fatal (containers and CI runners seldom permit them).
std::string setup_realtime(const plant::PlantNodeConfig& config) {
  std::string report;
  if (config.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      report += "memory locked";
    } else {
      report += std::string("mlockall not permitted (") + std::strerror(errno) + ")";
    }
  }
  if (config.rt_priority > 0) {
    sched_param param{};
    param.sched_priority = config.rt_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (!report.empty()) report += "; ";
    if (rc == 0) {
      report += "SCHED_FIFO priority " + std::to_string(config.rt_priority);
    } else {
      report += "SCHED_FIFO priority " + std::to_string(config.rt_priority) + " not permitted (" +
                std::strerror(rc) + ")";
    }
  }
  return report;
}

void sleep_until_ns(std::int64_t deadline_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  // Signals are blocked in this thread (ShutdownSignal), so EINTR only on odd occasions: retry.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

class PlantNode {
 public:
  PlantNode(dds::NodeContext& node, const plant::PlantNodeConfig& config,
            const scenario::Scenario& sc)
      : node_(node),
        config_(config),
        scenario_(sc),
        states_(node.participant, &node.counters),
        truths_(node.participant, &node.counters),
        warnings_(node.participant, &node.counters),
        commands_(node.participant, &node.counters) {
    for (std::uint32_t id : config.vehicle_ids) {
      Vehicle v{id, std::make_unique<scenario::ScenarioStepper>(sc),
                plant::ExternalRider(sc.vehicle, sc.rider.chest, sc.rider.speed.front_brake_share,
                                     sc.rider.roll.max_steer_rad)};
      vehicles_.push_back(std::move(v));
    }
    node.counters.vehicles = static_cast<std::uint32_t>(vehicles_.size());
    waitset_.attach_condition(warnings_.data_condition());
    waitset_.attach_condition(commands_.data_condition());
  }

  int run() {
    const bool lockstep = node_.options.mode == dds::TimingMode::kLockstep;
    if (!lockstep) {
      const std::string report = setup_realtime(config_);
      if (!report.empty()) spdlog::info("realtime: {}", report);
      realtime_report_ = report;
    }
    if (auto code = wait_to_start(lockstep)) return *code;
    node_.counters.set_state(health::ProcessState::kRunning, running_detail());
    spdlog::info("scenario '{}': {} vehicle(s), {} s at {} Hz, {} mode", scenario_.name,
                 vehicles_.size(), scenario_.duration_s, scenario_.output_rate_hz,
                 lockstep ? "lockstep" : "realtime");
    const auto wall_start = std::chrono::steady_clock::now();
    const std::optional<int> code = lockstep ? run_lockstep() : run_realtime();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (code) return *code;
    finish(wall_s);
    return 0;
  }

 private:
  std::string running_detail() const {
    std::string d = "scenario " + scenario_.name;
    if (!realtime_report_.empty()) d += "; " + realtime_report_;
    return d;
  }

  // Bounded waits for the peers; nothing when the run may start, else the exit code.
  std::optional<int> wait_to_start(bool lockstep) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::nanoseconds>(
                              std::chrono::duration<double>(config_.start_timeout_s));
    const auto wait = [&](auto matched) {
      while (!matched()) {
        if (node_.loop.stop_requested()) return false;
        if (std::chrono::steady_clock::now() >= deadline) return false;
        std::this_thread::sleep_for(milliseconds(10));
      }
      return true;
    };
    if (!wait([&] { return states_.matched_readers() >= config_.state_readers; })) {
      if (node_.loop.stop_requested()) return 0;
      const std::string what = std::to_string(states_.matched_readers()) + " of " +
                               std::to_string(config_.state_readers) +
                               " VehicleState readers matched within " +
                               std::to_string(config_.start_timeout_s) + " s";
      // Realtime: a state estimator publishes whether or not anyone listens; lockstep cannot
      // proceed without its answerer.
      if (!lockstep) {
        spdlog::warn("{}; starting anyway", what);
      } else {
        spdlog::error("lockstep: {}", what);
        return 1;
      }
    }
    if (lockstep && !wait([&] { return warnings_.matched_writers() >= 1; })) {
      if (node_.loop.stop_requested()) return 0;
      spdlog::error(
          "lockstep: no RiderWarning writer matched within {} s (is the warning_arbiter "
          "running on domain {}?)",
          config_.start_timeout_s, node_.options.domain_id);
      return 1;
    }
    return std::nullopt;
  }

  Vehicle* find(std::uint32_t id) {
    for (Vehicle& v : vehicles_) {
      if (v.id == id) return &v;
    }
    return nullptr;
  }

  void drop(const char* topic, std::uint32_t vehicle, const std::string& why) {
    const auto dropped = ++node_.counters.samples_dropped;
    if (dropped <= 10 || dropped % 1000 == 0) {
      spdlog::warn("dropped {} for vehicle {}: {} ({} dropped so far)", topic, vehicle, why,
                   dropped);
    }
  }

  // Takes every waiting warning and command. Lockstep applies only the warning that answers
  // the pending state (deterministic: each decision acts at the sample it belongs to); realtime
  // applies the newest of each vehicle.
  void take_inputs(bool lockstep) {
    warnings_.take_each([&](const msg::RiderWarning& w, const auto&) {
      const plant::WarningSample s = plant::to_sample(w);
      if (const std::string why = plant::invalid_field(s); !why.empty()) {
        return drop("RiderWarning", s.vehicle_id, why);
      }
      Vehicle* v = find(s.vehicle_id);
      if (v == nullptr || v->finished) return;
      const bool answers = gate_.settle(s);
      if (lockstep && !answers) return;
      v->stepper->set_warning(plant::rider_warning(s));
    });
    commands_.take_each([&](const msg::RiderCommand& c, const auto&) {
      const plant::CommandSample s = plant::to_sample(c);
      if (const std::string why = plant::invalid_field(s); !why.empty()) {
        return drop("RiderCommand", s.vehicle_id, why);
      }
      Vehicle* v = find(s.vehicle_id);
      if (v == nullptr || v->finished) return;
      v->external.accept(s, v->stepper->time_s());
    });
  }

  // Applies the external rider and publishes sample k of every running vehicle.
  void publish_samples() {
    for (Vehicle& v : vehicles_) {
      if (v.finished) continue;
      scenario::ScenarioStepper& s = *v.stepper;
      if (v.external.fresh(s.time_s())) {
        s.set_inputs(v.external.apply(s.inputs(), s.state(), s.time_s()));
        s.hold_rider_integrators(v.external.held_channels(s.time_s()));
        v.external.count_override();
      }
      // One stamp for both: the state and its truth are the same sample.
      const msg::Stamp stamp = dds::stamp_now(s.time_s());
      plant::to_state_message(s, v.id, stamp, state_);
      plant::to_truth_message(s, v.id, stamp, truth_);
      if (!states_.write(state_)) ++write_failures_;
      if (!truths_.write(truth_)) ++write_failures_;
      gate_.expect(v.id, state_.header().source_seq());
    }
  }

  // Steps every running vehicle to its next sample; false when all have finished.
  bool advance_all() {
    bool any = false;
    for (Vehicle& v : vehicles_) {
      if (v.finished) continue;
      if (v.stepper->done()) {
        v.finished = true;
        continue;
      }
      v.stepper->advance();
      any = true;
    }
    return any;
  }

  std::optional<int> run_lockstep() {
    const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(config_.lockstep_timeout_s));
    for (;;) {
      take_inputs(true);  // commands that came with the last warning act from this sample on
      publish_samples();
      const auto deadline = std::chrono::steady_clock::now() + timeout;
      for (;;) {
        take_inputs(true);
        if (gate_.open()) break;
        if (node_.loop.stop_requested()) return 0;
        if (std::chrono::steady_clock::now() >= deadline) {
          spdlog::error("lockstep: no RiderWarning for {} within {} s; stopping",
                        gate_.describe_pending(), config_.lockstep_timeout_s);
          return 1;
        }
        eprosima::fastdds::dds::ConditionSeq active;
        waitset_.wait(
            active,
            eprosima::fastrtps::Duration_t(
                0, static_cast<std::uint32_t>(std::chrono::nanoseconds(kStopPoll).count())));
      }
      if (!advance_all()) return std::nullopt;
    }
  }

  std::optional<int> run_realtime() {
    const auto period_ns = static_cast<std::int64_t>(1e9 / scenario_.output_rate_hz + 0.5);
    const plant::DeadlineSchedule schedule(dds::monotonic_ns() + period_ns, period_ns);
    for (long k = 0;; ++k) {
      if (!sleep_until_or_stop(schedule.deadline_ns(k))) return 0;
      const std::int64_t woke = dds::monotonic_ns();
      node_.counters.loop_jitter_us.record(schedule.lateness_us(k, woke));
      if (schedule.overrun(k, woke)) ++node_.counters.loop_overruns;
      take_inputs(false);
      publish_samples();
      // Sample k + 1 is computed half a period later (DeadlineSchedule), with the newest warning.
      if (!sleep_until_or_stop(schedule.step_ns(k))) return 0;
      take_inputs(false);
      if (!advance_all()) return std::nullopt;
    }
  }

  // Sleeps to an absolute instant in slices, so that a stop is seen even at low output rates;
  // false when a stop was requested.
  bool sleep_until_or_stop(std::int64_t deadline_ns) {
    for (;;) {
      if (node_.loop.stop_requested()) return false;
      const std::int64_t slice = dds::monotonic_ns() + std::chrono::nanoseconds(kStopPoll).count();
      if (slice >= deadline_ns) break;
      sleep_until_ns(slice);
    }
    sleep_until_ns(deadline_ns);
    return true;
  }

  void finish(double wall_s) {
    // Reliable lockstep readers get every sample before the process goes.
    states_.wait_for_acknowledgments(milliseconds(1000));
    truths_.wait_for_acknowledgments(milliseconds(1000));
    for (const Vehicle& v : vehicles_) {
      const scenario::ScenarioStepper& s = *v.stepper;
      const double simulated_s = s.time_s();
      spdlog::info(
          "vehicle {}: {} states, {:.3f} s simulated in {:.3f} s wall ({:.0f} steps/s){}{}{}", v.id,
          s.index() + 1, simulated_s, wall_s,
          wall_s > 0 ? static_cast<double>(s.index() + 1) / wall_s : 0.0,
          s.first_event() ? ", first event: " : ", no loss of control",
          s.first_event() ? integrator::describe(*s.first_event()) : "",
          v.external.overridden_samples() > 0
              ? ", " + std::to_string(v.external.overridden_samples()) + " samples overridden"
              : "");
    }
    const auto jitter = node_.counters.loop_jitter_us.summary();
    if (jitter.count > 0) {
      spdlog::info("loop jitter p50 {:.1f} us, p99 {:.1f} us, max {:.1f} us; {} overruns",
                   jitter.p50, jitter.p99, jitter.max, node_.counters.loop_overruns.load());
    }
    if (write_failures_) spdlog::warn("{} writes were refused by Fast DDS", write_failures_);
    node_.counters.set_state(health::ProcessState::kStopping, "scenario finished");
  }

  dds::NodeContext& node_;
  const plant::PlantNodeConfig& config_;
  const scenario::Scenario& scenario_;
  dds::Writer<msg::VehicleState> states_;
  dds::Writer<msg::PlantTruth> truths_;
  dds::Reader<msg::RiderWarning> warnings_;
  dds::Reader<msg::RiderCommand> commands_;
  eprosima::fastdds::dds::WaitSet waitset_;
  std::vector<Vehicle> vehicles_;
  plant::WarningGate gate_;
  msg::VehicleState state_;
  msg::PlantTruth truth_;
  std::uint64_t write_failures_ = 0;
  std::string realtime_report_;
};

int run(int argc, char** argv) {
  plant::PlantFlags flags;
  std::optional<plant::PlantNodeConfig> config;
  std::optional<scenario::Scenario> sc;

  dds::NodeSpec spec{"plant", "LeanGuard plant: DIP vehicle-rider simulation on CVODE",
                     "nodes/plant.yaml"};
  spec.add_options = [&](CLI::App& app) { flags.add_to(app); };
  spec.read_config = [&](config::YamlMap& map) {
    config = plant::read_plant_config(map, flags);
    // Loaded here, not in the body: a bad scenario must end the process before the
    // participant exists.
    sc = plant::load_configured_scenario(*config);
  };

  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    if (!config) {  // --config "" : no node config file
      config = plant::default_plant_config(flags, dds::config_dir());
      sc = plant::load_configured_scenario(*config);
    }
    PlantNode plant_node(node, *config, *sc);
    return plant_node.run();
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
