#include "components/common/dds/shutdown_signal.hpp"

#include <pthread.h>
#include <signal.h>

namespace leanguard::dds {
namespace {
sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}
}  // namespace

ShutdownSignal::ShutdownSignal() {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

ShutdownSignal::~ShutdownSignal() {
  done_ = true;
  if (watcher_.joinable()) watcher_.join();
}

void ShutdownSignal::on_signal(std::function<void(int)> handler) {
  watcher_ = std::thread([this, handler = std::move(handler)] {
    const sigset_t set = stop_signals();
    // Short waits so that the destructor can end the thread without a signal of its own.
    const timespec poll{0, 50'000'000};
    while (!done_) {
      siginfo_t info{};
      const int signal_number = sigtimedwait(&set, &info, &poll);
      if (signal_number > 0) {
        received_ = signal_number;
        handler(signal_number);
      }
    }
  });
}

}  // namespace leanguard::dds
