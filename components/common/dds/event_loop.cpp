#include "components/common/dds/event_loop.hpp"

#include <algorithm>

namespace leanguard::dds {

using eprosima::fastdds::dds::Condition;
using eprosima::fastdds::dds::ConditionSeq;

EventLoop::EventLoop() {
  waitset_.attach_condition(stop_condition_);
}

EventLoop::~EventLoop() {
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

void EventLoop::run(std::chrono::nanoseconds max_sleep) {
  const auto ns = max_sleep.count();
  const eprosima::fastrtps::Duration_t timeout(static_cast<std::int32_t>(ns / 1'000'000'000),
                                               static_cast<std::uint32_t>(ns % 1'000'000'000));
  ConditionSeq active;
  while (!stop_requested_) {
    active.clear();
    waitset_.wait(active, timeout);  // RETCODE_TIMEOUT simply means "periodic wake-up"
    for (auto& handler : handlers_) {
      if (std::find(active.begin(), active.end(), handler.condition) != active.end()) {
        handler.handle();
      }
    }
    for (auto& handle : wake_handlers_) handle();
  }
}

}  // namespace leanguard::dds
