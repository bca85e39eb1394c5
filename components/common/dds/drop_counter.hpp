#pragma once
// Dropped input samples, one account for every node (docs/system.md, "Bad input"): each drop
// counts in health's samples_dropped; the first few are logged one line each, later ones at
// most one line per log interval (naming how many went unlogged since the line before), so a
// flood of bad samples cannot flood the log; and, when the node asks for it, a DEGRADED cause of
// the node's health (HealthCounters::set_degraded_cause) from a drop until `hold` passes
// without one.
//
// The clock is injected (steady_clock by default) so that the latch and the throttling are
// testable; the log line goes to spdlog's warn unless a sink is given. A node attaches it to its
// EventLoop, which then runs its periodic work when it is due and not otherwise.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "components/common/health/health_counters.hpp"

namespace leanguard::dds {

class EventLoop;

class DropCounter {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  struct Options {
    // Empty: no DEGRADED latch (the drops are counted and logged only).
    std::string degraded_detail;
    std::chrono::nanoseconds hold = std::chrono::seconds(2);
    std::uint64_t logged_each = 10;  // drops logged one line each
    std::chrono::nanoseconds log_interval = std::chrono::seconds(1);
    Clock clock = [] { return std::chrono::steady_clock::now(); };
    std::function<void(const std::string&)> log;  // empty: spdlog::warn
  };

  DropCounter(health::HealthCounters& counters, Options options);
  // Latched: the cause `degraded_detail` from a drop until the hold has passed.
  DropCounter(health::HealthCounters& counters, std::string degraded_detail);
  // Counted and logged only.
  explicit DropCounter(health::HealthCounters& counters) : DropCounter(counters, Options{}) {}

  // One more dropped sample. `describe` says which and why ("state vehicle 3 seq 7: non-finite
  // in roll_rad"); it is called only when the drop is logged. Returns whether it was.
  bool drop(const std::function<std::string()>& describe);
  // For a node whose core counts its own drops: the core's total so far; the difference since
  // the last call counts as that many drops (described once). Returns whether it was logged.
  bool count_total(std::uint64_t total, const std::function<std::string()>& describe);
  // Samples refused below the node (a reader's undecodable payloads, Reader::undecodable(),
  // already counted in samples_dropped by the reader): each tick() takes the increase of
  // `total` as drops of `what` ("undecodable VehicleState samples"), logged and latched like
  // the others, without counting them twice.
  void watch_refused(std::function<std::uint64_t()> total, std::string what);
  // The node's periodic work: the refused samples above, then the cause clears once `hold`
  // passed since the last drop.
  void tick();
  // When tick() next has something to do: the latch's end (the clock's time point past the
  // hold), or time_point::max() when nothing is latched.
  std::chrono::steady_clock::time_point next_due() const;
  // Runs the refused samples' count after each of the loop's data handlers (where the takes
  // counted them), and tick() when the loop wakes; a drop latched in a data handler wakes the
  // loop by the latch's end. With the default clock only (the loop's is CLOCK_MONOTONIC). The
  // counter must outlive loop.run().
  void attach(EventLoop& loop);

  std::uint64_t total() const { return total_; }
  bool degraded() const { return degraded_; }

 private:
  bool add(std::uint64_t n, const std::function<std::string()>& describe,
           bool count_in_health = true);
  void take_refused();

  struct RefusedSource {
    std::function<std::uint64_t()> total;
    std::string what;
    std::uint64_t seen = 0;
  };
  std::vector<RefusedSource> refused_;

  health::HealthCounters& counters_;
  Options options_;
  std::uint64_t total_ = 0;
  std::uint64_t core_total_ = 0;  // count_total's last total
  std::uint64_t unlogged_ = 0;  // drops since the last line that no line named
  std::chrono::steady_clock::time_point last_log_{};  // the epoch: long before any drop
  std::chrono::steady_clock::time_point last_drop_{};
  bool degraded_ = false;
  EventLoop* loop_ = nullptr;
};

}  // namespace leanguard::dds
