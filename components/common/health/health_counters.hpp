#pragma once
// What a process counts about itself for the health topic. Written from the node's loop thread,
// read by the health publisher's thread: plain atomics, relaxed, since each counter is
// independent and only ever grows.

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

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

  // RUNNING's detail is kept while a DEGRADED cause is set (below): the node is then DEGRADED,
  // and RUNNING with that detail once the last cause clears. STOPPING ends every cause.
  void set_state(ProcessState state, std::string detail = {});
  ProcessState state() const;
  std::string detail() const;
  // The one policy of every node's DEGRADED: each part of the node that knows of a fault (bad
  // samples, vehicles without a warning, a peer lost) sets its own cause, by key, and clears it
  // once the fault is gone. While any cause is set the state is DEGRADED and the detail is the
  // causes' texts, "; "-joined in the order they were first set; a second set of the same key
  // replaces its text. Thread-safe.
  void set_degraded_cause(const std::string& key, std::string text);
  void clear_degraded_cause(const std::string& key);
  bool has_degraded_cause(const std::string& key) const;
  // One observer (the health publisher, which then publishes at once instead of polling), told
  // when set_state changes the state; a new detail alone is not a change. Called under the
  // state lock, so that once on_state_change({}) has returned it is never called again; it
  // must not call back in here.
  void on_state_change(std::function<void()> observer);

 private:
  // Under state_mutex_: state_ and detail_ from the asked state and the causes.
  void apply_locked(ProcessState asked);

  mutable std::mutex state_mutex_;
  std::function<void()> observer_;
  ProcessState state_ = ProcessState::kStarting;
  ProcessState asked_ = ProcessState::kStarting;  // what set_state said last
  std::string detail_;
  std::string asked_detail_;
  std::vector<std::pair<std::string, std::string>> causes_;  // key, text; in order of setting
};

}  // namespace leanguard::health
