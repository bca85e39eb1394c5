#include "components/common/dds/event_loop.hpp"

#include <algorithm>

namespace leanguard::dds {

using eprosima::fastdds::dds::Condition;
using eprosima::fastdds::dds::ConditionSeq;

EventLoop::EventLoop(DataDispatch dispatch) : dispatch_(dispatch) {
  waitset_.attach_condition(stop_condition_);
}

EventLoop::~EventLoop() {
  {
    std::lock_guard<std::mutex> lock(node_lock_);
    data_state_ = DataState::kOff;
  }
  for (auto& handler : handlers_) waitset_.detach_condition(*handler.condition);
  waitset_.detach_condition(stop_condition_);
}

void EventLoop::on_condition(Condition& condition, std::function<void()> handler) {
  handlers_.push_back({&condition, std::move(handler)});
  waitset_.attach_condition(condition);
}

void EventLoop::on_wake(std::function<void()> handler) {
  wake_handlers_.push_back(std::move(handler));
}

void EventLoop::request_stop() {
  stop_requested_ = true;
  stop_condition_.set_trigger_value(true);
}

void EventLoop::dispatch(const std::function<void()>& handler) {
  std::lock_guard<std::mutex> lock(node_lock_);
  if (data_state_ == DataState::kRunning) {
    handler();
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
    if (!data_came_before_run_) break;
  }
  std::lock_guard<std::mutex> lock(node_lock_);
  data_state_ = DataState::kRunning;
}

void EventLoop::run(std::chrono::nanoseconds max_sleep) {
  const auto ns = max_sleep.count();
  const eprosima::fastrtps::Duration_t timeout(static_cast<std::int32_t>(ns / 1'000'000'000),
                                               static_cast<std::uint32_t>(ns % 1'000'000'000));
  take_what_came_before_run();
  ConditionSeq active;
  while (!stop_requested_) {
    active.clear();
    waitset_.wait(active, timeout);  // RETCODE_TIMEOUT simply means "periodic wake-up"
    std::lock_guard<std::mutex> lock(node_lock_);
    for (auto& handler : handlers_) {
      if (std::find(active.begin(), active.end(), handler.condition) != active.end()) {
        handler.handle();
      }
    }
    for (auto& handle : wake_handlers_) handle();
  }
  std::lock_guard<std::mutex> lock(node_lock_);
  data_state_ = DataState::kOff;
}

}  // namespace leanguard::dds
