#include "components/common/dds/node.hpp"

#include <spdlog/spdlog.h>

#include <iostream>

#include "components/common/config/node_config.hpp"
#include "components/common/dds/contract.hpp"
#include "components/common/dds/health_publisher.hpp"
#include "components/common/dds/shutdown_signal.hpp"

namespace leanguard::dds {
namespace {

config::CommonNodeConfig read_node_config(const std::string& file, const NodeSpec& spec) {
  if (file.empty()) return {};
  auto map = config::YamlMap::load_file(file);
  const config::CommonNodeConfig common = config::read_common_node_keys(map);
  spec.read_config(map);
  map.finish();
  return common;
}

}  // namespace

int run_node(int argc, char** argv, const NodeSpec& spec,
             const std::function<int(NodeContext&)>& body) {
  ShutdownSignal shutdown;  // first, before any thread exists
  NodeCommandLine command_line(spec.name, spec.description, spec.default_config);
  spec.add_options(command_line.app());
  if (auto exit_code = command_line.parse(argc, argv)) return *exit_code;
  const NodeOptions& options = command_line.options();

  int exit_code = 0;
  try {
    const config::CommonNodeConfig common = read_node_config(options.config_file, spec);
    health::HealthCounters counters;
    ParticipantConfig participant_config = options.participant_config(spec.vehicle_ids());
    participant_config.naming = options.naming.value_or(naming_from(common.naming));
    participant_config.vehicles = options.serve_vehicles.value_or(common.serve_vehicles);
    // A shard's name says which vehicles it serves.
    if (!participant_config.vehicles.all()) {
      std::string name =
          "leanguard/" + options.program + "/vehicles=" + participant_config.vehicles.text();
      // Within Fast DDS's 255 characters, as participant_name() keeps them.
      if (name.size() > 255) name = name.substr(0, name.rfind(',', 251)) + ",...";
      participant_config.participant_name = name;
    }
    Participant participant(participant_config);
    EventLoop loop(options.mode == TimingMode::kRealtime ? DataDispatch::kInline
                                                         : DataDispatch::kLoopThread);
    shutdown.on_signal([&loop](int) { loop.request_stop(); });
    HealthPublisher health(
        participant, spec.name, counters,
        std::chrono::nanoseconds(static_cast<long long>(common.health_period_s * 1e9)));
    // Every node refuses a peer of another contract by name (contract.hpp).
    ContractWatch contract_watch(participant, counters, spec.name);
    spdlog::info(
        "joined domain {} with profile '{}' ({}), mode {}, contract {}, {} naming, "
        "vehicles {}, {}",
        options.domain_id, options.dds_profile, options.dds_profiles_file, to_string(options.mode),
        to_string(kContract), to_string(participant_config.naming),
        participant_config.vehicles.text(),
        options.security_dir.empty()
            ? std::string("no DDS Security")
            : "DDS Security as '" + options.program + "' (" + options.security_dir + ")");
    NodeContext context{options, participant, counters, loop};
    exit_code = body(context);
    counters.set_state(health::ProcessState::kStopping);
    spdlog::info("stopping{}",
                 shutdown.received() ? " on signal " + std::to_string(shutdown.received()) : "");
  } catch (const config::ConfigError& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const SetupError& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << spec.name << ": fatal: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}

}  // namespace leanguard::dds
