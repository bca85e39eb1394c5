#pragma once
// The node's main loop and the one lock that serialises the node's code. Two ways in:
//  - on_data(reader, handler): the handler runs in the Fast DDS thread that delivered the
//    reader's sample, right away. The per-sample path of every LeanGuard node goes this way:
//    handing the sample to another thread costs one more thread wake-up per hop, which on the
//    VMs measured here doubled the chain's latency (docs/latency.md, "dispatch").
//  - on_condition / on_wake: handlers run in run()'s thread (a WaitSet woken by a condition, a
//    stop request, or the instant the periodic work said it is next due: a heartbeat, a
//    supervision deadline). Nothing due, the loop sleeps until data or a stop: no idle polling.
// Every handler, whichever thread runs it, holds the node lock, so a node's code never runs
// twice at once and needs no locks of its own. No data handler runs after run() returned.
// Rule that keeps this free of deadlock: a handler run by the loop thread must not take from a
// reader dispatched with on_data (Fast DDS holds that reader's lock while it calls us).

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

namespace leanguard::dds {

// Where on_data handlers run. kInline only where the node's writes cannot block: a handler in
// Fast DDS's receive thread that writes to a full reliable KEEP_ALL history (lockstep) waits
// for acknowledgements that this same thread would have to receive, until max_blocking_time.
// Realtime writers are best effort or KEEP_LAST and never wait.
enum class DataDispatch { kInline, kLoopThread };

class EventLoop {
 public:
  explicit EventLoop(DataDispatch dispatch = DataDispatch::kInline);
  ~EventLoop();
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  // Calls `handler` in the delivering Fast DDS thread whenever `reader` (a dds::Reader) has new
  // samples, from run() on; take them all in the handler. run() first calls it itself for
  // samples that came before. With kLoopThread, the same as on_condition(data_condition()).
  template <class DataSource>
  void on_data(DataSource& reader, std::function<void()> handler) {
    if (dispatch_ == DataDispatch::kLoopThread) {
      on_condition(reader.data_condition(), std::move(handler));
      return;
    }
    data_handlers_.push_back(std::make_unique<std::function<void()>>(std::move(handler)));
    std::function<void()>* registered = data_handlers_.back().get();
    reader.set_data_handler([this, registered] { dispatch(*registered); });
  }

  // Calls `handler` in run()'s thread whenever `condition` is triggered. For a reader, pass its
  // data_condition() and take its samples in the handler (an untaken sample keeps it triggered).
  void on_condition(eprosima::fastdds::dds::Condition& condition, std::function<void()> handler);

  // What a wake handler returns when none of its work is due until more data comes.
  static constexpr std::int64_t kNothingDue = std::numeric_limits<std::int64_t>::max();
  // Calls `handler` in run()'s thread after every wake-up (data, condition or due instant), for
  // periodic work. It returns the CLOCK_MONOTONIC instant [ns] its work is next due, or
  // kNothingDue; the loop sleeps until the earliest of them.
  void on_wake(std::function<std::int64_t()> handler);
  // Runs after every data handler, in its thread and under the node lock (a check of what the
  // handlers' takes counted, such as undecodable samples).
  void after_data(std::function<void()> handler);

  // A data handler made work due at `due_ns` (CLOCK_MONOTONIC): wakes the loop if it planned
  // to sleep past it, so that its wake handlers plan again. Costs one atomic load otherwise;
  // call it with the earliest instant the sample can have made due (a vehicle's first sample:
  // its deadline). Thread-safe.
  void wake_by(std::int64_t due_ns);
  // Wakes the loop now (something its wake handlers look at changed: a writer went). Thread-safe.
  void wake_now() { wake_condition_.set_trigger_value(true); }

  // Thread-safe; the loop returns after the handlers of the current wake-up.
  void request_stop();
  bool stop_requested() const { return stop_requested_.load(); }
  // Triggered from the stop request on: attach it to a WaitSet of the node's own (a wait outside
  // run()) so that the stop ends that wait too.
  eprosima::fastdds::dds::GuardCondition& stop_condition() { return stop_condition_; }

  // Runs until request_stop(). Data handlers run from its start until it returns, then never
  // again.
  void run();

 private:
  void dispatch(const std::function<void()>& handler);
  void take_what_came_before_run();

  struct Handler {
    eprosima::fastdds::dds::Condition* condition;
    std::function<void()> handle;
  };
  eprosima::fastdds::dds::WaitSet waitset_;
  eprosima::fastdds::dds::GuardCondition stop_condition_;
  eprosima::fastdds::dds::GuardCondition wake_condition_;  // wake_by
  std::vector<Handler> handlers_;
  std::vector<std::function<std::int64_t()>> wake_handlers_;
  std::vector<std::function<void()>> after_data_;
  // The instant run() sleeps until: written under the node lock, read by wake_by.
  std::atomic<std::int64_t> planned_wake_ns_{kNothingDue};
  DataDispatch dispatch_;
  std::vector<std::unique_ptr<std::function<void()>>> data_handlers_;
  std::mutex node_lock_;
  enum class DataState { kBeforeRun, kRunning, kOff };
  DataState data_state_ = DataState::kBeforeRun;  // guarded by node_lock_
  bool data_came_before_run_ = false;             // guarded by node_lock_
  std::atomic<bool> stop_requested_{false};
};

}  // namespace leanguard::dds
