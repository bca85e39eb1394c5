// warning_watch: what a display of one vehicle sees, with when it saw it. Prints one line per
// RiderWarning of --vehicle, one per VehicleState that starts a new writer incarnation, and one
// whenever the warnings miss their QoS deadline (a display's own verdict that it is told
// nothing: UNAVAILABLE to the rider), each with this host's CLOCK_MONOTONIC at reception and,
// last, CLOCK_REALTIME (for a shell script's `date +%s%N`), until SIGTERM:
//   state <recv_ns> <incarnation> <seq> <publish_ns> <recv_realtime_ns>
//   warning <recv_ns> <level> <reason> <incarnation> <seq> <heartbeat 0|1> <source_ns>
//     <recv_realtime_ns>
//   silence <now_ns> <deadline misses so far> <now_realtime_ns>
// and, when it stops, what it took of every vehicle and how many writers it matched:
//   end <states taken> <warnings taken> <vehicle_state writers> <warning writers>
// (publish_ns: the state's publish stamp; source_ns: the warning's source stamp, the
// publication of the state it was decided on; CLOCK_MONOTONIC, one host)
// (level and reason as the IDL's enumerator numbers, the incarnation in hex as the plant logs
// it). For the fault tests
// (tests/integration/incarnation_recovery.sh, tests/integration/node_restart.sh) and the DDS
// Security test, where a display without credentials must take nothing of the pipeline
// (tests/integration/security.sh).
#include <chrono>
#include <cinttypes>
#include <cstdio>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/VehicleState.h"

namespace leanguard {
namespace {

int run(int argc, char** argv) {
  std::uint32_t vehicle = 1;
  dds::NodeSpec spec{"warning_watch", "test tool: prints one vehicle's warnings as received"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--vehicle", vehicle, "the vehicle id to watch");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    // The warnings' reader counts on its own, so that its deadline misses are the warnings'.
    health::HealthCounters warning_counters;
    dds::Reader<msg::RiderWarning> warnings(node.participant, &warning_counters);
    dds::Reader<msg::VehicleState> states(node.participant, &node.counters);
    bool any_state = false;
    std::uint64_t incarnation = 0;
    std::uint64_t states_taken = 0;
    std::uint64_t warnings_taken = 0;
    node.loop.on_condition(states.data_condition(), [&] {
      states_taken += states.take_each([&](const msg::VehicleState& s, const auto&) {
        if (s.vehicle_id() != vehicle) return;
        if (any_state && s.header().source_incarnation() == incarnation) return;
        any_state = true;
        incarnation = s.header().source_incarnation();
        std::printf("state %" PRId64 " %#" PRIx64 " %" PRIu64 " %" PRId64 " %" PRId64 "\n",
                    dds::monotonic_ns(), incarnation,
                    static_cast<std::uint64_t>(s.header().source_seq()),
                    static_cast<std::int64_t>(s.header().publish_stamp().monotonic_ns()),
                    dds::realtime_ns());
        std::fflush(stdout);
      });
    });
    node.loop.on_condition(warnings.data_condition(), [&] {
      warnings_taken += warnings.take_each([&](const msg::RiderWarning& w, const auto&) {
        if (w.vehicle_id() != vehicle) return;
        std::printf("warning %" PRId64 " %d %d %#" PRIx64 " %" PRIu64 " %d %" PRId64 " %" PRId64
                    "\n",
                    dds::monotonic_ns(), static_cast<int>(w.level()),
                    static_cast<int>(w.unavailable_reason()),
                    static_cast<std::uint64_t>(w.header().source_incarnation()),
                    static_cast<std::uint64_t>(w.header().source_seq()), w.heartbeat() ? 1 : 0,
                    static_cast<std::int64_t>(w.header().source_stamp().monotonic_ns()),
                    dds::realtime_ns());
        std::fflush(stdout);
      });
    });
    // The warning reader's deadline misses, looked at every 20 ms (they come from Fast DDS's
    // own timer, which does not wake this loop).
    std::uint64_t misses_seen = 0;
    node.loop.on_wake([&] {
      const std::int64_t next_look_ns = dds::monotonic_ns() + 20'000'000;
      const std::uint64_t misses = warning_counters.deadline_misses;
      if (misses == misses_seen) return next_look_ns;
      misses_seen = misses;
      std::printf("silence %" PRId64 " %" PRIu64 " %" PRId64 "\n", dds::monotonic_ns(), misses,
                  dds::realtime_ns());
      std::fflush(stdout);
      return next_look_ns;
    });
    node.counters.set_state(health::ProcessState::kRunning);
    node.loop.run();
    std::printf("end %" PRIu64 " %" PRIu64 " %d %d\n", states_taken, warnings_taken,
                states.matched_writers(), warnings.matched_writers());
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
