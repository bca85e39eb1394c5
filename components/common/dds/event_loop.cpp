#include "components/common/dds/event_loop.hpp"

#include <algorithm>

#include "components/common/dds/clock.hpp"

namespace leanguard::dds {

using eprosima::fastdds::dds::Condition;
using eprosima::fastdds::dds::ConditionSeq;

EventLoop::EventLoop(DataDispatch dispatch) : dispatch_(dispatch) {
  waitset_.attach_condition(stop_condition_);
  waitset_.attach_condition(wake_condition_);
}

EventLoop::~EventLoop() {
  {
    std::lock_guard<std::mutex> lock(node_lock_);
    data_state_ = DataState::kOff;
  }
  for (auto& handler : handlers_) waitset_.detach_condition(*handler.condition);
  waitset_.detach_condition(stop_condition_);
  waitset_.detach_condition(wake_condition_);
}

void EventLoop::on_condition(Condition& condition, std::function<void()> handler) {
  handlers_.push_back({&condition, std::move(handler)});
  waitset_.attach_condition(condition);
}

void EventLoop::on_wake(std::function<std::int64_t()> handler) {
  wake_handlers_.push_back(std::move(handler));
}

void EventLoop::after_data(std::function<void()> handler) {
  after_data_.push_back(std::move(handler));
}

void EventLoop::wake_by(std::int64_t due_ns) {
  if (due_ns < planned_wake_ns_.load(std::memory_order_relaxed))
    wake_condition_.set_trigger_value(true);
}

void EventLoop::request_stop() {
  stop_requested_ = true;
  stop_condition_.set_trigger_value(true);
}

void EventLoop::dispatch(const std::function<void()>& handler) {
  std::lock_guard<std::mutex> lock(node_lock_);
  if (data_state_ == DataState::kRunning) {
    handler();
    for (auto& after : after_data_) after();
  } else if (data_state_ == DataState::kBeforeRun) {
    data_came_before_run_ = true;  // left for take_what_came_before_run()
  }
}

// Fast DDS calls a data handler with that reader's lock held, so whoever holds the node lock
// must never wait for a reader's lock. Hence samples that came before run() are taken here
// without the node lock, while dispatch() only notes them; and again if more came meanwhile.
// A sample arriving between the last pass and kRunning after the bounded number of passes
// waits for the next one.
void EventLoop::take_what_came_before_run() {
  for (int pass = 0; pass < 8; ++pass) {
    {
      std::lock_guard<std::mutex> lock(node_lock_);
      data_came_before_run_ = false;
    }
    for (auto& handler : data_handlers_) (*handler)();
    std::lock_guard<std::mutex> lock(node_lock_);
    for (auto& after : after_data_) after();
    if (!data_came_before_run_) break;
  }
  std::lock_guard<std::mutex> lock(node_lock_);
  data_state_ = DataState::kRunning;
}

namespace {

// A due instant already past still sleeps this long: a handler whose due instant does not move
// once it ran (a comparison rounded the other way) cannot spin the loop.
constexpr std::int64_t kMinSleepNs = 100'000;

eprosima::fastrtps::Duration_t sleep_until(std::int64_t due_ns) {
  if (due_ns == EventLoop::kNothingDue) return eprosima::fastrtps::c_TimeInfinite;
  const std::int64_t ns = std::max(due_ns - monotonic_ns(), kMinSleepNs);
  return {static_cast<std::int32_t>(std::min<std::int64_t>(ns / 1'000'000'000, 1 << 30)),
          static_cast<std::uint32_t>(ns % 1'000'000'000)};
}

}  // namespace

void EventLoop::run() {
  take_what_came_before_run();
  ConditionSeq active;
  std::int64_t due_ns = kNothingDue;
  {
    std::lock_guard<std::mutex> lock(node_lock_);
    for (auto& handle : wake_handlers_) due_ns = std::min(due_ns, handle());
    planned_wake_ns_ = due_ns;
  }
  while (!stop_requested_) {
    active.clear();
    waitset_.wait(active, sleep_until(due_ns));  // RETCODE_TIMEOUT: work is due
    std::lock_guard<std::mutex> lock(node_lock_);
    // Reset before the handlers run: a wake_by from now on (a data handler, after this lock)
    // triggers it again for the next wait.
    wake_condition_.set_trigger_value(false);
    for (auto& handler : handlers_) {
      if (std::find(active.begin(), active.end(), handler.condition) != active.end()) {
        handler.handle();
      }
    }
    due_ns = kNothingDue;
    for (auto& handle : wake_handlers_) due_ns = std::min(due_ns, handle());
    planned_wake_ns_ = due_ns;
  }
  std::lock_guard<std::mutex> lock(node_lock_);
  data_state_ = DataState::kOff;
}

}  // namespace leanguard::dds
