// state_sender: writes a known VehicleState stream (test_vehicle_states.hpp) for the
// multi-process round-trip test: waits for its readers, writes every sample of every vehicle
// interleaved, then waits until all were acknowledged (reliable QoS: --mode lockstep).
#include <cstdio>

#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "tests/integration/tools/test_vehicle_states.hpp"

namespace leanguard {
namespace {

int run(int argc, char** argv) {
  std::uint32_t vehicles = 3;
  std::uint64_t count = 1000;
  std::uint64_t seed = 1;
  int readers = 1;
  dds::NodeSpec spec{"state_sender", "test tool: writes a known VehicleState stream"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--vehicles", vehicles, "vehicle ids 1..N")->check(CLI::Range(1u, 1000u));
    app.add_option("--count", count, "samples per vehicle")->check(CLI::Range(1ull, 10000000ull));
    app.add_option("--seed", seed, "stream seed");
    app.add_option("--readers", readers, "readers to wait for")->check(CLI::Range(1, 100));
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    dds::Writer<msg::VehicleState> writer(node.participant, &node.counters);
    node.counters.set_state(health::ProcessState::kRunning);
    if (!writer.wait_for_readers(readers, std::chrono::seconds(20))) {
      std::fprintf(stderr, "state_sender: no %d reader(s) matched within 20 s\n", readers);
      return 1;
    }
    std::uint64_t failed = 0;
    for (std::uint64_t seq = 1; seq <= count && !node.loop.stop_requested(); ++seq) {
      for (std::uint32_t vehicle = 1; vehicle <= vehicles; ++vehicle) {
        auto sample = testing::make_test_state(seed, vehicle, seq);
        if (!writer.write(sample)) ++failed;
      }
    }
    const bool acknowledged = writer.wait_for_acknowledgments(std::chrono::seconds(30));
    std::printf("state_sender: wrote %llu samples (%llu refused), %s\n",
                static_cast<unsigned long long>(node.counters.samples_out.load()),
                static_cast<unsigned long long>(failed),
                acknowledged ? "all acknowledged" : "NOT all acknowledged");
    return failed == 0 && acknowledged ? 0 : 1;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
