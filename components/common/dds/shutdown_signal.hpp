#pragma once
// SIGINT/SIGTERM turned into an ordinary callback in an ordinary thread. Construct it first in
// main, before any other thread exists (Fast DDS starts threads with the participant): it blocks
// both signals for the whole process so that only its own watcher thread receives them, with
// sigtimedwait, where any code may run (no async-signal-safety rules).

#include <atomic>
#include <functional>
#include <thread>

namespace leanguard::dds {

class ShutdownSignal {
 public:
  ShutdownSignal();
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  // Starts watching; `handler(signal_number)` runs in the watcher thread, once per signal.
  void on_signal(std::function<void(int)> handler);
  // The last signal received, 0 if none.
  int received() const { return received_.load(); }

 private:
  std::atomic<bool> done_{false};
  std::atomic<int> received_{0};
  std::thread watcher_;
};

}  // namespace leanguard::dds
