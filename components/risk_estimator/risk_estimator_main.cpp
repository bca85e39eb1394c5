// risk_estimator: MODEL.md sections 7-8 per vehicle and state sample (SYSTEM.md). Joins
// VehicleState, RoadPosition and RoadHorizon; publishes RiskAssessment. The risk library lands
// with the risk issue; until then the node joins the domain with all of its endpoints, counts
// its inputs and publishes its health, and publishes no assessment it did not compute.
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

int run(int argc, char** argv) {
  const dds::NodeSpec spec{"risk_estimator",
                           "LeanGuard risk estimator: admissible roll interval and preview"};
  return dds::run_node(argc, argv, spec, [](dds::NodeContext& node) {
    dds::Reader<msg::VehicleState> states(node.participant, &node.counters);
    dds::Reader<msg::RoadPosition> positions(node.participant, &node.counters);
    dds::Reader<msg::RoadHorizon> horizons(node.participant, &node.counters);
    dds::Writer<msg::RiskAssessment> assessments(node.participant, &node.counters);

    const auto drain = [](auto& reader) { reader.take_each([](const auto&, const auto&) {}); };
    node.loop.on_condition(states.data_condition(), [&] { drain(states); });
    node.loop.on_condition(positions.data_condition(), [&] { drain(positions); });
    node.loop.on_condition(horizons.data_condition(), [&] { drain(horizons); });
    node.counters.set_state(health::ProcessState::kRunning,
                            "risk model not loaded: publishes no assessment yet");
    node.loop.run();
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
