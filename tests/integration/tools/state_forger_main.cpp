// state_forger: an unauthenticated process on the host that injects VehicleState samples. It
// waits for the real writer's next state of --vehicle, copies it (so that every field is
// plausible and on the map), gives it --seq and, with --incarnation, another writer
// incarnation (default: the real writer's own, the hardest case for a consumer), and writes it
// --count times, --interval apart, to every VehicleState reader. With --blind it waits for
// nothing and writes a default sample of --vehicle (seq and incarnation as given) to whatever
// reader matches meanwhile: an intruder that cannot discover the pipeline, as under DDS
// Security without credentials. Its last line says how many readers it matched. For the fault
// tests (tests/integration/incarnation_recovery.sh) and the DDS Security test
// (tests/integration/security.sh).
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <optional>
#include <thread>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "leanguard_idl/VehicleState.h"

namespace leanguard {
namespace {

int run(int argc, char** argv) {
  std::uint32_t vehicle = 1;
  std::uint64_t seq = 1'000'000'000;
  std::optional<std::uint64_t> incarnation;
  int count = 1;
  double interval_s = 0.1;
  int readers = 2;
  bool blind = false;
  dds::NodeSpec spec{"state_forger", "test tool: injects a forged VehicleState"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--vehicle", vehicle, "the vehicle to forge a state of");
    app.add_option("--seq", seq, "the forged sample's seq");
    app.add_option("--incarnation", incarnation,
                   "the forged writer incarnation (default: the real one's)");
    app.add_option("--count", count, "copies to write")->check(CLI::Range(1, 1000));
    app.add_option("--interval", interval_s, "seconds between copies")
        ->check(CLI::Range(0.0, 10.0));
    app.add_option("--readers", readers, "VehicleState readers to wait for")
        ->check(CLI::Range(1, 100));
    app.add_flag("--blind", blind, "wait for no reader and no real state");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    dds::Reader<msg::VehicleState> states(node.participant, &node.counters);
    dds::Writer<msg::VehicleState> writer(node.participant, &node.counters);
    node.counters.set_state(health::ProcessState::kRunning);
    std::optional<msg::VehicleState> real;
    if (blind) {
      real.emplace();
      real->vehicle_id(vehicle);
      real->header().source_incarnation(incarnation.value_or(0));
    } else if (!writer.wait_for_readers(readers, std::chrono::seconds(20))) {
      std::fprintf(stderr, "state_forger: no %d VehicleState reader(s) within 20 s\n", readers);
      return 1;
    }
    node.loop.on_condition(states.data_condition(), [&] {
      states.take_each([&](const msg::VehicleState& s, const auto&) {
        if (s.vehicle_id() == vehicle && s.header().source_seq() != seq) real = s;
      });
      if (real) node.loop.request_stop();
    });
    const std::int64_t give_up_ns = dds::monotonic_ns() + 20'000'000'000;
    node.loop.on_wake([&] {
      if (dds::monotonic_ns() >= give_up_ns) node.loop.request_stop();
      return give_up_ns;
    });
    if (!real) node.loop.run();
    if (!real) {
      std::fprintf(stderr, "state_forger: no state of vehicle %u within 20 s\n", vehicle);
      return 1;
    }
    msg::VehicleState forged = *real;
    const std::uint64_t real_seq = forged.header().source_seq();
    forged.header().source_seq(seq);
    if (incarnation) forged.header().source_incarnation(*incarnation);
    int written = 0;
    const std::int64_t at_ns = dds::monotonic_ns();
    // Copies spaced by --interval: a reader that matched this writer late still gets one.
    for (int i = 0; i < count; ++i) {
      if (i > 0) std::this_thread::sleep_for(std::chrono::duration<double>(interval_s));
      written += writer.write(forged) ? 1 : 0;
    }
    std::printf("state_forger: wrote %d x vehicle %u seq %" PRIu64 " incarnation %#" PRIx64
                " after the real seq %" PRIu64 " to %d matched readers at %" PRId64 "\n",
                written, vehicle, seq,
                static_cast<std::uint64_t>(forged.header().source_incarnation()), real_seq,
                writer.matched_readers(), at_ns);
    return written == count ? 0 : 1;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
