// road_map: the map ECU (SYSTEM.md). Subscribes VehicleState; publishes RoadPosition per state
// and RoadHorizon ahead of each vehicle. Map matching lands with the road issue; until then the
// node joins the domain with all of its endpoints, counts the states it receives and publishes
// its health, and publishes no position it could not compute.
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

int run(int argc, char** argv) {
  const dds::NodeSpec spec{"road_map", "LeanGuard road map: map matching and road horizon"};
  return dds::run_node(argc, argv, spec, [](dds::NodeContext& node) {
    dds::Reader<msg::VehicleState> states(node.participant, &node.counters);
    dds::Writer<msg::RoadPosition> positions(node.participant, &node.counters);
    dds::Writer<msg::RoadHorizon> horizons(node.participant, &node.counters);

    node.loop.on_condition(states.data_condition(),
                           [&] { states.take_each([](const auto&, const auto&) {}); });
    node.counters.set_state(health::ProcessState::kRunning,
                            "no road loaded: publishes no position yet");
    node.loop.run();
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
