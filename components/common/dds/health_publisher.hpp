#pragma once
// Publishes the process's ComponentHealth at a fixed period (default 2 Hz) from its own thread
// (named "lg_health"), on absolute deadlines, reading the HealthCounters the node's loop
// updates, and at once when the counters' state changes (a launcher waiting for RUNNING does
// not wait a period). Between those the thread sleeps: no poll, which on the 2-core VM cost 50
// wake-ups a second per process beside the pipeline (docs/latency.md). The last sample, sent on
// destruction, says HEALTH_STOPPING.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "components/common/dds/endpoints.hpp"
#include "components/common/health/health_counters.hpp"

namespace leanguard::dds {

class HealthPublisher {
 public:
  HealthPublisher(Participant& participant, std::string component_name,
                  health::HealthCounters& counters,
                  std::chrono::nanoseconds period = std::chrono::milliseconds(500),
                  std::uint32_t instance_id = 0 /* 0: the process id */);
  ~HealthPublisher();
  HealthPublisher(const HealthPublisher&) = delete;
  HealthPublisher& operator=(const HealthPublisher&) = delete;

  // Publishes one sample now, outside the period (for example on a state change).
  void publish_now();

 private:
  void publish(msg::HealthState state);
  void run();

  Writer<msg::ComponentHealth> writer_;
  health::HealthCounters& counters_;
  std::chrono::nanoseconds period_;
  msg::ComponentHealth sample_;
  std::int64_t start_ns_;
  std::uint64_t publication_count_ = 0;
  std::mutex publish_mutex_;  // publish_now() may race the periodic thread
  // Lock order: the counters' state lock, then wake_mutex_ (the observer); wake_mutex_ is never
  // held while publishing or reading the counters.
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool state_changed_ = false;
  std::thread thread_;
};

msg::HealthState to_wire(health::ProcessState state);

}  // namespace leanguard::dds
