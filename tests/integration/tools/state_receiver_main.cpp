// state_receiver: the other end of the round-trip test. Checks every VehicleState against the
// stream regenerated from the seed: all fields bit for bit, the key, and per-vehicle order with
// no gap and no duplicate. Exits 0 only when every sample of every vehicle arrived intact.
#include <cstdio>
#include <vector>

#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "tests/integration/tools/test_vehicle_states.hpp"

namespace leanguard {
namespace {

int run(int argc, char** argv) {
  std::uint32_t vehicles = 3;
  std::uint64_t count = 1000;
  std::uint64_t seed = 1;
  double timeout_s = 60.0;
  dds::NodeSpec spec{"state_receiver", "test tool: checks a known VehicleState stream"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--vehicles", vehicles, "vehicle ids 1..N")->check(CLI::Range(1u, 1000u));
    app.add_option("--count", count, "samples per vehicle")->check(CLI::Range(1ull, 10000000ull));
    app.add_option("--seed", seed, "stream seed");
    app.add_option("--timeout", timeout_s, "seconds to wait for the whole stream");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    dds::Reader<msg::VehicleState> reader(node.participant, &node.counters);
    std::vector<std::uint64_t> last_seq(vehicles + 1, 0);
    std::vector<std::int64_t> last_publish_ns(vehicles + 1, 0);
    std::uint64_t received = 0;
    std::uint64_t errors = 0;
    const auto report = [&](const char* what, std::uint32_t vehicle, std::uint64_t seq,
                            const std::string& detail) {
      if (++errors <= 10) {
        std::fprintf(stderr, "state_receiver: vehicle %u seq %llu: %s %s\n", vehicle,
                     static_cast<unsigned long long>(seq), what, detail.c_str());
      }
    };
    const std::uint64_t expected_total = count * vehicles;
    node.loop.on_condition(reader.data_condition(), [&] {
      reader.take_each([&](const msg::VehicleState& s, const auto&) {
        ++received;
        const auto vehicle = s.vehicle_id();
        const auto seq = s.header().source_seq();
        if (vehicle < 1 || vehicle > vehicles) return report("unknown key", vehicle, seq, "");
        if (seq != last_seq[vehicle] + 1) {
          report("out of order, expected", vehicle, seq, std::to_string(last_seq[vehicle] + 1));
        }
        last_seq[vehicle] = seq;
        const auto difference =
            testing::first_difference(s, testing::make_test_state(seed, vehicle, seq));
        if (!difference.empty()) report("corrupted field", vehicle, seq, difference);
        const auto publish_ns = s.header().publish_stamp().monotonic_ns();
        if (publish_ns < last_publish_ns[vehicle])
          report("publish stamp went back", vehicle, seq, "");
        last_publish_ns[vehicle] = publish_ns;
      });
      if (received >= expected_total) node.loop.request_stop();
    });
    const std::int64_t give_up_ns =
        dds::monotonic_ns() + static_cast<std::int64_t>(timeout_s * 1e9);
    node.loop.on_wake([&] {
      if (dds::monotonic_ns() >= give_up_ns) node.loop.request_stop();
      return give_up_ns;
    });
    node.counters.set_state(health::ProcessState::kRunning);
    node.loop.run();
    std::uint64_t complete = 0;
    for (std::uint32_t v = 1; v <= vehicles; ++v) complete += last_seq[v] == count ? 1 : 0;
    std::printf("state_receiver: %llu/%llu samples, %llu/%u vehicles complete, %llu errors\n",
                static_cast<unsigned long long>(received),
                static_cast<unsigned long long>(expected_total),
                static_cast<unsigned long long>(complete), vehicles,
                static_cast<unsigned long long>(errors));
    return received == expected_total && complete == vehicles && errors == 0 ? 0 : 1;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
