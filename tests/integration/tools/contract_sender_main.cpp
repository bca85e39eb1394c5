// contract_sender: a node that publishes a plain VehicleState stream of one vehicle (seq 1, 2,
// ... every --interval s, speed_mps and yaw_rad as given), built twice (tests/integration/
// contract.cmake): from the real IDL (contract_sender) and from an altered copy in which
// VehicleState has one more field, z_m, between y_m and yaw_rad (contract_sender_altered).
// A reader of the real type that took the altered bytes would read the speed one place late:
// the yaw as speed, z_m as yaw. It waits --wait s for --readers VehicleState readers, writes
// --count samples, waits for their acknowledgement, and its last line says how many readers
// matched. For tests/integration/contract.sh.
#include <chrono>
#include <cstdio>
#include <thread>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/contract.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "leanguard_idl/VehicleState.h"

namespace leanguard {
namespace {

int run(int argc, char** argv) {
  std::uint32_t vehicle = 1;
  int count = 40;
  double interval_s = 0.1;
  int readers = 1;
  double wait_s = 10.0;
  double speed_mps = 7.25;
  double yaw_rad = 0.5;
  dds::NodeSpec spec{"contract_sender", "test tool: a VehicleState stream of one vehicle"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--vehicle", vehicle, "its vehicle_id");
    app.add_option("--count", count, "samples to write")->check(CLI::Range(1, 100000));
    app.add_option("--interval", interval_s, "seconds between samples")
        ->check(CLI::Range(0.0, 10.0));
    app.add_option("--readers", readers, "VehicleState readers to wait for")
        ->check(CLI::Range(1, 100));
    app.add_option("--wait", wait_s, "seconds to wait for them; then it writes anyway")
        ->check(CLI::Range(0.0, 60.0));
    app.add_option("--speed", speed_mps, "every sample's speed_mps");
    app.add_option("--yaw", yaw_rad, "every sample's yaw_rad");
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    dds::Writer<msg::VehicleState> writer(node.participant, &node.counters);
    node.counters.set_state(health::ProcessState::kRunning);
    const bool matched = writer.wait_for_readers(
        readers, std::chrono::milliseconds(static_cast<long long>(wait_s * 1e3)));
    msg::VehicleState state;
    state.vehicle_id(vehicle);
    state.header().source_incarnation(0x5eed0000u + vehicle);
    state.yaw_rad(yaw_rad);
    state.speed_mps(speed_mps);
#ifdef LEANGUARD_CONTRACT_ALTERED
    // Where a reader of the real type would find yaw_rad.
    state.z_m(-99.0);
#endif
    int written = 0;
    for (int seq = 1; seq <= count && !node.loop.stop_requested(); ++seq) {
      if (seq > 1) std::this_thread::sleep_for(std::chrono::duration<double>(interval_s));
      state.header().source_seq(static_cast<unsigned long long>(seq));
      state.header().source_stamp().sim_time_s(seq * interval_s);
      state.header().source_stamp().monotonic_ns(dds::monotonic_ns());
      state.header().source_stamp().realtime_ns(dds::realtime_ns());
      state.header().publish_stamp().sim_time_s(seq * interval_s);
      written += writer.write(state) ? 1 : 0;
    }
    const bool acknowledged = writer.wait_for_acknowledgments(std::chrono::seconds(10));
    std::printf(
        "contract_sender: contract %s, wrote %d samples of vehicle %u, %s, matched %d "
        "readers (%s after %.1f s)\n",
        dds::to_string(dds::kContract).c_str(), written, vehicle,
        acknowledged ? "all acknowledged" : "NOT all acknowledged", writer.matched_readers(),
        matched ? "as many as asked" : "fewer than asked", wait_s);
    std::fflush(stdout);
    return written == count ? 0 : 1;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
