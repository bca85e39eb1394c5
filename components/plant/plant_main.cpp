// plant: the simulated vehicle and rider (SYSTEM.md). Publishes VehicleState and PlantTruth;
// listens to RiderWarning (the rider's reaction) and RiderCommand (an external rider).
// The DIP simulation itself lands with the plant issue; until then the node joins the domain
// with all of its endpoints, counts what it receives and publishes its health; it publishes no
// state, since any state it published now would be invented.
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

int run(int argc, char** argv) {
  const dds::NodeSpec spec{"plant", "LeanGuard plant: DIP vehicle-rider simulation on CVODE"};
  return dds::run_node(argc, argv, spec, [](dds::NodeContext& node) {
    dds::Writer<msg::VehicleState> states(node.participant, &node.counters);
    dds::Writer<msg::PlantTruth> truths(node.participant, &node.counters);
    dds::Reader<msg::RiderWarning> warnings(node.participant, &node.counters);
    dds::Reader<msg::RiderCommand> commands(node.participant, &node.counters);

    node.loop.on_condition(warnings.data_condition(),
                           [&] { warnings.take_each([](const auto&, const auto&) {}); });
    node.loop.on_condition(commands.data_condition(),
                           [&] { commands.take_each([](const auto&, const auto&) {}); });
    node.counters.set_state(health::ProcessState::kRunning,
                            "no scenario loaded: publishes no state yet");
    node.loop.run();
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
