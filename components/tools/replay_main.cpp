// replay: publishes a recorded ride's VehicleStates on the domain, so that a logged ride (the
// recorder's vehicle_state.csv, or any trace.csv: components/tools/recorded_ride.hpp) runs
// through road_map, risk_estimator and warning_arbiter as the live source's states did
// (docs/operations.md, "Replaying a ride"). It stands where the plant or a vehicle's state
// estimator stands, as a new writer incarnation; the states keep their recorded seqs and
// simulation times and are stamped with this host's clocks when published.
//   realtime  state k at start + (t_k - t_0) / --speed on CLOCK_MONOTONIC (absolute deadlines,
//             clock_nanosleep TIMER_ABSTIME), so the nodes see the recording's pace
//   lockstep  publish state k, wait (at most --lockstep-timeout seconds) for the RiderWarning that
//             answers it (tracking::LockstepGate, the plant's hand-shake), then state k + 1:
//             the nodes decide exactly what they decided on the live run, whatever the load
//   replay --input FILE [--vehicle-id N] [--speed X] [--mode realtime|lockstep]
//          [--state-readers N] [--start-timeout S] [--lockstep-timeout S] [--domain N] ...
// Exit: 0 every state published (lockstep: and answered), or stopped by SIGINT/SIGTERM; 1 no
// answer within the timeout (lockstep) or nobody to answer; 2 bad flags or a bad file, named
// file:line: column, before the process joins the domain.
#include <spdlog/spdlog.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "components/common/tracking/lockstep_gate.hpp"
#include "components/common/tracking/source_freshness.hpp"
#include "components/tools/recorded_ride.hpp"
#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/VehicleState.h"

namespace leanguard {
namespace {

using std::chrono::milliseconds;

struct ReplayFlags {
  std::string input;
  std::optional<std::uint32_t> vehicle_id;
  double speed = 1.0;
  int state_readers = 1;
  double start_timeout_s = 20.0;
  double lockstep_timeout_s = 5.0;
};

std::chrono::nanoseconds seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

// Sleeps to an absolute CLOCK_MONOTONIC instant in slices of 50 ms, so that a stop is seen;
// false when a stop was requested.
bool sleep_until_or_stop(const dds::EventLoop& loop, std::int64_t deadline_ns) {
  constexpr std::int64_t kSlice_ns = 50'000'000;
  for (;;) {
    if (loop.stop_requested()) return false;
    const std::int64_t until_ns = std::min(deadline_ns, dds::monotonic_ns() + kSlice_ns);
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(until_ns / 1'000'000'000);
    ts.tv_nsec = static_cast<long>(until_ns % 1'000'000'000);
    // Signals are blocked in this thread (ShutdownSignal), so EINTR only on odd occasions.
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
    if (until_ns == deadline_ns) return !loop.stop_requested();
  }
}

// Until `matched()` holds, a stop is requested or `timeout` passed; true when it holds.
template <class Matched>
bool wait_for(const dds::EventLoop& loop, std::chrono::nanoseconds timeout, Matched matched) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!matched()) {
    if (loop.stop_requested() || std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(milliseconds(10));
  }
  return true;
}

int run(int argc, char** argv) {
  ReplayFlags flags;
  std::uint32_t vehicle_id = 0;
  CLI::Option* vehicle_option = nullptr;
  tools::RecordedRide ride;
  dds::NodeSpec spec{"replay", "LeanGuard replay: a recorded ride's VehicleStates on the domain"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--input", flags.input,
                   "the recorder's vehicle_state.csv, or a trace.csv (batch runner, trace_merge)")
        ->required()
        ->check(CLI::ExistingFile);
    vehicle_option =
        app.add_option("--vehicle-id", vehicle_id,
                       "publish the states as this vehicle (a trace.csv's default: 1)");
    app.add_option("--speed", flags.speed,
                   "realtime: the recording's pace times this (2: twice as fast)")
        ->check(CLI::Range(0.01, 100.0))
        ->capture_default_str();
    app.add_option("--state-readers", flags.state_readers,
                   "VehicleState readers to wait for before the first state")
        ->check(CLI::Range(0, 64))
        ->capture_default_str();
    app.add_option("--start-timeout", flags.start_timeout_s,
                   "longest wait for those readers and, in lockstep, the RiderWarning writer")
        ->check(CLI::Range(0.1, 3600.0))
        ->capture_default_str();
    app.add_option("--lockstep-timeout", flags.lockstep_timeout_s,
                   "lockstep: longest wait for the RiderWarning of each state")
        ->check(CLI::Range(0.1, 3600.0))
        ->capture_default_str();
  };
  // The ride is read here, before the participant exists: its vehicles name the participant,
  // and a bad file ends the process (exit 2) before it joined the domain.
  spec.vehicle_ids = [&] {
    try {
      if (vehicle_option->count() > 0) flags.vehicle_id = vehicle_id;
      ride = tools::read_recorded_ride(flags.input, flags.vehicle_id);
    } catch (const std::runtime_error& e) {
      throw dds::SetupError(e.what());
    }
    return ride.vehicle_ids;
  };

  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    const bool lockstep = node.options.mode == dds::TimingMode::kLockstep;
    dds::Writer<msg::VehicleState> states(node.participant, &node.counters);
    std::optional<dds::Reader<msg::RiderWarning>> warnings;
    if (lockstep) warnings.emplace(node.participant, &node.counters);
    const std::uint64_t incarnation = tracking::new_writer_incarnation();
    node.counters.vehicles = static_cast<std::uint32_t>(ride.vehicle_ids.size());

    // As the plant starts: its readers first, and in lockstep the answerer.
    if (!wait_for(node.loop, seconds(flags.start_timeout_s),
                  [&] { return states.matched_readers() >= flags.state_readers; })) {
      if (node.loop.stop_requested()) return 0;
      const std::string what =
          std::to_string(states.matched_readers()) + " of " + std::to_string(flags.state_readers) +
          " VehicleState readers matched within " + std::to_string(flags.start_timeout_s) + " s";
      if (lockstep) {
        spdlog::error("lockstep: {}", what);
        return 1;
      }
      spdlog::warn("{}; starting anyway", what);
    }
    if (lockstep && !wait_for(node.loop, seconds(flags.start_timeout_s),
                              [&] { return warnings->matched_writers() >= 1; })) {
      if (node.loop.stop_requested()) return 0;
      spdlog::error(
          "lockstep: no RiderWarning writer matched within {} s (is the "
          "warning_arbiter running on domain {}?)",
          flags.start_timeout_s, node.options.domain_id);
      return 1;
    }
    node.counters.set_state(health::ProcessState::kRunning, "replaying " + flags.input);
    const double t0_s = ride.states.front().header().source_stamp().sim_time_s();
    const double t_end_s = ride.states.back().header().source_stamp().sim_time_s();
    spdlog::info("{}: {} states of {} vehicle(s), {:.3f} s to {:.3f} s, {} mode, incarnation {:#x}",
                 flags.input, ride.states.size(), ride.vehicle_ids.size(), t0_s, t_end_s,
                 lockstep ? "lockstep" : "realtime", incarnation);

    eprosima::fastdds::dds::WaitSet waitset;
    if (warnings) waitset.attach_condition(warnings->data_condition());
    tracking::LockstepGate gate;
    const std::int64_t start_ns = dds::monotonic_ns();
    std::uint64_t write_failures = 0;
    for (msg::VehicleState& state : ride.states) {
      const double t_s = state.header().source_stamp().sim_time_s();
      if (!lockstep) {
        const auto offset = seconds((t_s - t0_s) / flags.speed);
        if (!sleep_until_or_stop(node.loop, start_ns + offset.count())) return 0;
      }
      state.header().source_stamp(dds::stamp_now(t_s));  // a state is its own source
      state.header().source_incarnation(incarnation);
      if (!states.write(state)) ++write_failures;
      if (!lockstep) continue;
      gate.expect(state.vehicle_id(), state.header().source_seq());
      const std::int64_t deadline_ns =
          dds::monotonic_ns() + seconds(flags.lockstep_timeout_s).count();
      for (;;) {
        warnings->take_each([&](const msg::RiderWarning& w, const auto&) {
          gate.settle(w.vehicle_id(), w.header().source_seq());
        });
        if (gate.open()) break;
        if (node.loop.stop_requested()) return 0;
        if (dds::monotonic_ns() >= deadline_ns) {
          spdlog::error("lockstep: no RiderWarning for {} within {} s; stopping",
                        gate.describe_pending(), flags.lockstep_timeout_s);
          return 1;
        }
        eprosima::fastdds::dds::ConditionSeq active;
        waitset.wait(active, eprosima::fastrtps::Duration_t(0, 50'000'000));
      }
    }
    states.wait_for_acknowledgments(milliseconds(1000));
    const double wall_s = static_cast<double>(dds::monotonic_ns() - start_ns) * 1e-9;
    spdlog::info("replayed {} states ({:.3f} s recorded) in {:.3f} s wall{}", ride.states.size(),
                 t_end_s - t0_s, wall_s,
                 write_failures ? ", " + std::to_string(write_failures) + " writes refused" : "");
    node.counters.set_state(health::ProcessState::kStopping, "replay finished");
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
