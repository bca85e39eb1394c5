// warning_arbiter: MODEL.md section 9 plus hysteresis and input supervision (SYSTEM.md).
// Subscribes RiskAssessment; publishes RiderWarning. The arbiter state machine lands with the
// arbiter issue; until then the node joins the domain with all of its endpoints, counts its
// inputs and publishes its health, and publishes no warning it did not decide.
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard {
namespace {

int run(int argc, char** argv) {
  const dds::NodeSpec spec{"warning_arbiter", "LeanGuard warning arbiter: rider warning levels"};
  return dds::run_node(argc, argv, spec, [](dds::NodeContext& node) {
    dds::Reader<msg::RiskAssessment> assessments(node.participant, &node.counters);
    dds::Writer<msg::RiderWarning> warnings(node.participant, &node.counters);

    node.loop.on_condition(assessments.data_condition(),
                           [&] { assessments.take_each([](const auto&, const auto&) {}); });
    node.counters.set_state(health::ProcessState::kRunning,
                            "arbiter not configured: publishes no warning yet");
    node.loop.run();
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
