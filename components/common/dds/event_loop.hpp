#pragma once
// The node's main loop: one WaitSet in the node's own thread, woken by its readers' data, by
// guard conditions, by a stop request, or by a timeout for periodic work. Handlers run in this
// thread only; Fast DDS's threads never run node code.

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <vector>

namespace leanguard::dds {

class EventLoop {
 public:
  EventLoop();
  ~EventLoop();
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  // Calls `handler` whenever `condition` is triggered. For a reader, pass its data_condition()
  // and take its samples in the handler (an untaken sample keeps the condition triggered).
  void on_condition(eprosima::fastdds::dds::Condition& condition, std::function<void()> handler);
  // Calls `handler` after every wake-up (data or timeout), for periodic work.
  void on_wake(std::function<void()> handler);

  // Thread-safe; the loop returns after the handlers of the current wake-up.
  void request_stop();
  bool stop_requested() const { return stop_requested_.load(); }

  // Runs until request_stop(); wakes at least every `max_sleep`.
  void run(std::chrono::nanoseconds max_sleep = std::chrono::milliseconds(100));

 private:
  struct Handler {
    eprosima::fastdds::dds::Condition* condition;
    std::function<void()> handle;
  };
  eprosima::fastdds::dds::WaitSet waitset_;
  eprosima::fastdds::dds::GuardCondition stop_condition_;
  std::vector<Handler> handlers_;
  std::vector<std::function<void()>> wake_handlers_;
  std::atomic<bool> stop_requested_{false};
};

}  // namespace leanguard::dds
