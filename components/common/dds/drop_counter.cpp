#include "components/common/dds/drop_counter.hpp"

#include <spdlog/spdlog.h>

#include <type_traits>
#include <utility>

#include "components/common/dds/event_loop.hpp"

namespace leanguard::dds {
namespace {
const std::string kCauseKey = "dropped input samples";
}  // namespace

DropCounter::DropCounter(health::HealthCounters& counters, Options options)
    : counters_(counters), options_(std::move(options)) {
  if (!options_.log) {
    options_.log = [](const std::string& line) { spdlog::warn("{}", line); };
  }
}

DropCounter::DropCounter(health::HealthCounters& counters, std::string degraded_detail)
    : DropCounter(counters, [&] {
        Options o;
        o.degraded_detail = std::move(degraded_detail);
        return o;
      }()) {}

bool DropCounter::drop(const std::function<std::string()>& describe) {
  return add(1, describe);
}

bool DropCounter::count_total(std::uint64_t total, const std::function<std::string()>& describe) {
  if (total <= core_total_) return false;
  const std::uint64_t n = total - core_total_;
  core_total_ = total;
  return add(n, describe);
}

bool DropCounter::add(std::uint64_t n, const std::function<std::string()>& describe,
                      bool count_in_health) {
  const auto now = options_.clock();
  total_ += n;
  if (count_in_health) counters_.samples_dropped += n;
  last_drop_ = now;
  if (!degraded_ && !options_.degraded_detail.empty()) {
    degraded_ = true;
    counters_.set_degraded_cause(kCauseKey, options_.degraded_detail);
  }
  if (degraded_ && loop_ != nullptr) loop_->wake_by(next_due().time_since_epoch().count());
  // The first drops one line each; then a line once the interval has passed since the last.
  const bool log = total_ - n < options_.logged_each || now - last_log_ >= options_.log_interval;
  if (!log) {
    unlogged_ += n;
    return false;
  }
  std::string line = "dropped " + describe() + " (" + std::to_string(total_) + " dropped so far";
  if (unlogged_ > 0) line += ", " + std::to_string(unlogged_) + " not logged since the last line";
  line += ")";
  options_.log(line);
  unlogged_ = 0;
  last_log_ = now;
  return true;
}

void DropCounter::watch_refused(std::function<std::uint64_t()> total, std::string what) {
  RefusedSource source{std::move(total), std::move(what)};
  source.seen = source.total();
  refused_.push_back(std::move(source));
}

void DropCounter::take_refused() {
  for (RefusedSource& source : refused_) {
    const std::uint64_t total = source.total();
    if (total <= source.seen) continue;
    const std::uint64_t n = total - source.seen;
    source.seen = total;
    add(n, [&] { return std::to_string(n) + " " + source.what; }, false);
  }
}

void DropCounter::tick() {
  take_refused();
  if (degraded_ && options_.clock() - last_drop_ > options_.hold) {
    degraded_ = false;
    counters_.clear_degraded_cause(kCauseKey);
  }
}

std::chrono::steady_clock::time_point DropCounter::next_due() const {
  if (!degraded_) return std::chrono::steady_clock::time_point::max();
  return last_drop_ +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(options_.hold) +
         std::chrono::nanoseconds(1);
}

void DropCounter::attach(EventLoop& loop) {
  static_assert(std::is_same_v<std::chrono::steady_clock::duration, std::chrono::nanoseconds>);
  loop_ = &loop;
  loop.after_data([this] { take_refused(); });
  loop.on_wake([this] {
    tick();
    const auto due = next_due();
    return due == std::chrono::steady_clock::time_point::max() ? EventLoop::kNothingDue
                                                               : due.time_since_epoch().count();
  });
}

}  // namespace leanguard::dds
