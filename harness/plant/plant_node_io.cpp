#include "harness/plant/plant_node_io.hpp"

#include <pthread.h>
#include <sched.h>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

#include "components/common/dds/clock.hpp"
#include "components/common/tracking/source_freshness.hpp"
#include "harness/plant/plant_wire.hpp"

namespace leanguard::plant {

using std::chrono::milliseconds;

std::string setup_realtime(const PlantNodeConfig& config) {
  std::string report;
  if (config.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      report += "memory locked";
    } else {
      report += std::string("mlockall not permitted (") + std::strerror(errno) + ")";
    }
  }
  if (config.rt_priority > 0) {
    sched_param param{};
    param.sched_priority = config.rt_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (!report.empty()) report += "; ";
    if (rc == 0) {
      report += "SCHED_FIFO priority " + std::to_string(config.rt_priority);
    } else {
      report += "SCHED_FIFO priority " + std::to_string(config.rt_priority) + " not permitted (" +
                std::strerror(rc) + ")";
    }
  }
  return report;
}

PlantNodeIo::PlantNodeIo(dds::NodeContext& node)
    : node_(node),
      states_(node.participant, &node.counters),
      truths_(node.participant, &node.counters),
      warnings_(node.participant, &node.counters),
      commands_(node.participant, &node.counters),
      incarnation_(tracking::new_writer_incarnation()),
      drops_(node.counters) {
  waitset_.attach_condition(warnings_.data_condition());
  waitset_.attach_condition(commands_.data_condition());
  waitset_.attach_condition(node_.loop.stop_condition());
  stop_waitset_.attach_condition(node_.loop.stop_condition());
}

std::uint64_t PlantNodeIo::publish(std::uint32_t vehicle_id, const scenario::ScenarioStepper& s) {
  // One stamp for both: the state and its truth are the same sample.
  const msg::Stamp stamp = dds::stamp_now(s.time_s());
  to_state_message(s, vehicle_id, stamp, state_);
  to_truth_message(s, vehicle_id, stamp, truth_);
  state_.header().source_incarnation(incarnation_);
  truth_.header().source_incarnation(incarnation_);
  if (!states_.write(state_)) ++write_failures_;
  if (!truths_.write(truth_)) ++write_failures_;
  return state_.header().source_seq();
}

void PlantNodeIo::take(const std::function<void(const WarningSample&)>& on_warning,
                       const std::function<void(const CommandSample&)>& on_command) {
  warnings_.take_each([&](const msg::RiderWarning& w, const auto&) { on_warning(to_sample(w)); });
  commands_.take_each([&](const msg::RiderCommand& c, const auto&) { on_command(to_sample(c)); });
}

void PlantNodeIo::wait_for_inputs(std::chrono::nanoseconds timeout) {
  eprosima::fastdds::dds::ConditionSeq active;
  const std::int64_t ns = std::max<std::int64_t>(timeout.count(), 0);
  waitset_.wait(active,
                eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1'000'000'000),
                                               static_cast<std::uint32_t>(ns % 1'000'000'000)));
}

std::int64_t PlantNodeIo::now_ns() {
  return dds::monotonic_ns();
}

void PlantNodeIo::sleep_until_ns(std::int64_t deadline_ns) {
  // Up to the last millisecond on the stop condition, so that a stop ends a long sleep (a low
  // output rate) without polling; the rest with clock_nanosleep, whose absolute wake-up is the
  // precise one (and the one SCHED_FIFO schedules promptly).
  constexpr std::int64_t kPreciseNs = 1'000'000;
  if (const std::int64_t coarse_ns = deadline_ns - kPreciseNs - now_ns(); coarse_ns > 0) {
    eprosima::fastdds::dds::ConditionSeq active;
    stop_waitset_.wait(active, eprosima::fastrtps::Duration_t(
                                   static_cast<std::int32_t>(coarse_ns / 1'000'000'000),
                                   static_cast<std::uint32_t>(coarse_ns % 1'000'000'000)));
    if (node_.loop.stop_requested()) return;
  }
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  // Signals are blocked in this thread (ShutdownSignal), so EINTR only on odd occasions: retry.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

void PlantNodeIo::dropped(const char* topic, std::uint32_t vehicle_id, const std::string& why) {
  drops_.drop([&] { return fmt::format("{} for vehicle {}: {}", topic, vehicle_id, why); });
}

std::optional<int> PlantNodeIo::wait_to_start(const PlantNodeConfig& config, bool lockstep) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                             std::chrono::duration<double>(config.start_timeout_s));
  const auto wait = [&](auto matched) {
    while (!matched()) {
      if (node_.loop.stop_requested()) return false;
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(milliseconds(10));
    }
    return true;
  };
  if (!wait([&] { return states_.matched_readers() >= config.state_readers; })) {
    if (node_.loop.stop_requested()) return 0;
    const std::string what =
        std::to_string(states_.matched_readers()) + " of " + std::to_string(config.state_readers) +
        " VehicleState readers matched within " + std::to_string(config.start_timeout_s) + " s";
    // Realtime: a state estimator publishes whether or not anyone listens; lockstep cannot
    // proceed without its answerer.
    if (!lockstep) {
      spdlog::warn("{}; starting anyway", what);
    } else {
      spdlog::error("lockstep: {}", what);
      return 1;
    }
  }
  if (lockstep && !wait([&] { return warnings_.matched_writers() >= 1; })) {
    if (node_.loop.stop_requested()) return 0;
    spdlog::error(
        "lockstep: no RiderWarning writer matched within {} s (is the warning_arbiter running on "
        "domain {}?)",
        config.start_timeout_s, node_.options.domain_id);
    return 1;
  }
  return std::nullopt;
}

void PlantNodeIo::flush() {
  states_.wait_for_acknowledgments(milliseconds(1000));
  truths_.wait_for_acknowledgments(milliseconds(1000));
}

}  // namespace leanguard::plant
