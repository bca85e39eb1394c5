#pragma once
// What a process counts about itself for the health topic. Written from the node's loop thread,
// read by the health publisher's thread: plain atomics, relaxed, since each counter is
// independent and only ever grows.

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "components/common/health/percentile_window.hpp"

namespace leanguard::health {

enum class ProcessState { kStarting, kRunning, kDegraded, kStopping };

struct HealthCounters {
  std::atomic<std::uint64_t> samples_in{0};
  std::atomic<std::uint64_t> samples_out{0};
  std::atomic<std::uint64_t> samples_dropped{0};
  std::atomic<std::uint64_t> deadline_misses{0};
  std::atomic<std::uint64_t> loop_overruns{0};
  std::atomic<std::uint32_t> vehicles{0};
  PercentileWindow latency_us{1024};
  PercentileWindow loop_jitter_us{1024};

  void set_state(ProcessState state, std::string detail = {});
  ProcessState state() const;
  std::string detail() const;
  // One observer (the health publisher, which then publishes at once instead of polling), told
  // when set_state changes the state; a new detail alone is not a change. Called under the
  // state lock, so that once on_state_change({}) has returned it is never called again; it
  // must not call back in here.
  void on_state_change(std::function<void()> observer);

 private:
  mutable std::mutex state_mutex_;
  std::function<void()> observer_;
  ProcessState state_ = ProcessState::kStarting;
  std::string detail_;
};

}  // namespace leanguard::health
