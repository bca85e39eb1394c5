// leanguard_echo: one LeanGuard topic on standard output as CSV, with the recorder's columns
// (components/recorder/topic_csv.hpp), for a look at a running deployment from a shell:
//   leanguard_echo TOPIC [--count N] [--mode realtime|lockstep] [--domain N] [--dds-profile P]
// TOPIC is the topic's name with or without its prefix (leanguard/v1/, leanguard/ for health):
// vehicle_state, road_position, road_horizon, risk, warning, plant_truth, rider_command or
// health. It ends after N samples, or on SIGINT/SIGTERM. Logs go to standard error.
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>

#include "components/common/dds/node.hpp"
#include "components/common/dds/topics.hpp"
#include "components/recorder/topic_csv.hpp"

namespace leanguard {
namespace {

// Calls f with a null pointer of the wire type named `topic`; false when no topic has the name.
template <class F>
bool with_topic_type(std::string_view topic, F&& f) {
  bool found = false;
  const auto check = [&](auto* type) {
    using T = std::remove_pointer_t<decltype(type)>;
    // The full name (leanguard/v1/vehicle_state, leanguard/health) or its last part.
    const std::string_view name = dds::TopicTraits<T>::topic_name;
    const std::string_view last = name.substr(name.rfind('/') + 1);
    if (found || (topic != name && topic != last)) return;
    found = true;
    f(type);
  };
  check(static_cast<msg::VehicleState*>(nullptr));
  check(static_cast<msg::RoadPosition*>(nullptr));
  check(static_cast<msg::RoadHorizon*>(nullptr));
  check(static_cast<msg::RiskAssessment*>(nullptr));
  check(static_cast<msg::RiderWarning*>(nullptr));
  check(static_cast<msg::PlantTruth*>(nullptr));
  check(static_cast<msg::RiderCommand*>(nullptr));
  check(static_cast<msg::ComponentHealth*>(nullptr));
  return found;
}

int run(int argc, char** argv) {
  std::string topic;
  long long count = 0;
  dds::NodeSpec spec{"leanguard_echo", "LeanGuard echo: one topic on standard output as CSV"};
  spec.add_options = [&](CLI::App& app) {
    app.add_option(
           "topic", topic,
           "vehicle_state, road_position, road_horizon, risk, warning, plant_truth, "
           "rider_command or health (the full name, leanguard/v1/vehicle_state, may be given)")
        ->required()
        ->check([](const std::string& name) -> std::string {
          return with_topic_type(name, [](auto*) {}) ? "" : "no LeanGuard topic is named " + name;
        });
    app.add_option("--count", count, "end after this many samples (0: until stopped)")
        ->check(CLI::NonNegativeNumber);
  };
  return dds::run_node(argc, argv, spec, [&](dds::NodeContext& node) {
    with_topic_type(topic, [&](auto* type) {
      using T = std::remove_pointer_t<decltype(type)>;
      TopicCsv<T> echo(node.participant, node.counters, "/dev/stdout");
      echo.flush();
      std::size_t left = count > 0 ? static_cast<std::size_t>(count) : static_cast<std::size_t>(-1);
      const auto take = [&] {
        left -= echo.take(left);
        echo.flush();
        if (left == 0) node.loop.request_stop();
      };
      node.loop.on_data(echo.reader(), take);
      node.counters.set_state(health::ProcessState::kRunning, "echoing " + topic);
      node.loop.run();
      if (left != 0) take();
    });
    return 0;
  });
}

}  // namespace
}  // namespace leanguard

int main(int argc, char** argv) {
  return leanguard::run(argc, argv);
}
