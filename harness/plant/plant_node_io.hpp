#pragma once
// The plant node's side of the world for PlantRunner: its four topics (VehicleState and
// PlantTruth out, RiderWarning and RiderCommand in), CLOCK_MONOTONIC with absolute sleeps, the
// node's stop request, the start-up waits for its peers, and the realtime extras (SCHED_FIFO,
// mlockall). Compiled into the plant executable only: it is the DDS part of the node.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "components/common/dds/drop_counter.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/node.hpp"
#include "harness/plant/plant_config.hpp"
#include "harness/plant/plant_runner.hpp"
#include "leanguard_idl/PlantTruth.h"
#include "leanguard_idl/RiderCommand.h"
#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/VehicleState.h"

// Inside namespace leanguard so that dds:: means ours: Fast DDS declares a global ::dds.
namespace leanguard::plant {

// mlockall and SCHED_FIFO as configured: what was done or refused, reported, never fatal
// (containers and CI runners seldom permit them); empty when neither is asked for.
std::string setup_realtime(const PlantNodeConfig& config);

class PlantNodeIo final : public PlantIo {
 public:
  explicit PlantNodeIo(dds::NodeContext& node);

  std::uint64_t publish(std::uint32_t vehicle_id, const scenario::ScenarioStepper& s) override;
  void take(const std::function<void(const WarningSample&)>& on_warning,
            const std::function<void(const CommandSample&)>& on_command) override;
  void wait_for_inputs(std::chrono::nanoseconds timeout) override;
  std::int64_t now_ns() override;
  void sleep_until_ns(std::int64_t deadline_ns) override;
  bool stop_requested() override { return node_.loop.stop_requested(); }
  void dropped(const char* topic, std::uint32_t vehicle_id, const std::string& why) override;

  // Bounded waits for the peers before step 0 (start_timeout_s): the VehicleState readers, and
  // in lockstep the RiderWarning writer. Nothing when the run may start, else the exit code.
  std::optional<int> wait_to_start(const PlantNodeConfig& config, bool lockstep);
  // Waits (at most 1 s) until reliable readers acknowledged every sample written.
  void flush();
  std::uint64_t write_failures() const { return write_failures_; }
  // This run's writer incarnation (header.source_incarnation of every state and truth).
  std::uint64_t incarnation() const { return incarnation_; }

 private:
  dds::NodeContext& node_;
  dds::Writer<msg::VehicleState> states_;
  dds::Writer<msg::PlantTruth> truths_;
  dds::Reader<msg::RiderWarning> warnings_;
  dds::Reader<msg::RiderCommand> commands_;
  eprosima::fastdds::dds::WaitSet waitset_;       // inputs and the stop request
  eprosima::fastdds::dds::WaitSet stop_waitset_;  // the stop request alone
  msg::VehicleState state_;
  msg::PlantTruth truth_;
  std::uint64_t incarnation_;
  std::uint64_t write_failures_ = 0;
  // Invalid warnings and commands: counted and logged, without a DEGRADED latch
  // (docs/plant.md).
  dds::DropCounter drops_;
};

}  // namespace leanguard::plant
