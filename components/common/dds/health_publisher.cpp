#include "components/common/dds/health_publisher.hpp"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <array>

#include "components/common/dds/contract.hpp"

namespace leanguard::dds {

msg::HealthState to_wire(health::ProcessState state) {
  switch (state) {
    case health::ProcessState::kStarting:
      return msg::HEALTH_STARTING;
    case health::ProcessState::kRunning:
      return msg::HEALTH_RUNNING;
    case health::ProcessState::kDegraded:
      return msg::HEALTH_DEGRADED;
    case health::ProcessState::kStopping:
      return msg::HEALTH_STOPPING;
  }
  return msg::HEALTH_DEGRADED;
}

HealthPublisher::HealthPublisher(Participant& participant, std::string component_name,
                                 health::HealthCounters& counters, std::chrono::nanoseconds period,
                                 std::uint32_t instance_id)
    : writer_(participant), counters_(counters), period_(period), start_ns_(monotonic_ns()) {
  const auto pid = static_cast<std::uint32_t>(getpid());
  std::array<char, 65> host{};
  gethostname(host.data(), host.size() - 1);
  component_name.resize(std::min<std::size_t>(component_name.size(), 32));
  sample_.component_name(component_name);
  sample_.instance_id(instance_id == 0 ? pid : instance_id);
  sample_.pid(pid);
  sample_.host(std::string(host.data()));
  // This build's contract, in the sample's stable prefix: what peers check first.
  sample_.contract_version(kContract.version);
  sample_.contract_hash(kContract.hash);
  publish(to_wire(counters_.state()));
  counters_.on_state_change([this] {
    {
      std::lock_guard lock(wake_mutex_);
      state_changed_ = true;
    }
    wake_.notify_all();
  });
  thread_ = std::thread([this] { run(); });
  pthread_setname_np(thread_.native_handle(), "lg_health");
}

HealthPublisher::~HealthPublisher() {
  counters_.on_state_change({});
  {
    std::lock_guard lock(wake_mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  publish(msg::HEALTH_STOPPING);
  // Reliable and transient local: give matched readers a moment to acknowledge the last word.
  writer_.wait_for_acknowledgments(std::chrono::milliseconds(200));
}

void HealthPublisher::publish_now() {
  publish(to_wire(counters_.state()));
}

void HealthPublisher::publish(msg::HealthState state) {
  std::lock_guard lock(publish_mutex_);
  const std::int64_t now_ns = monotonic_ns();
  ++publication_count_;
  sample_.header().source_seq(publication_count_);
  sample_.header().publish_stamp().sim_time_s(0.0);
  sample_.state(state);
  sample_.uptime_s(static_cast<double>(now_ns - start_ns_) * 1e-9);
  sample_.vehicles(counters_.vehicles.load());
  sample_.samples_in(counters_.samples_in.load());
  sample_.samples_out(counters_.samples_out.load());
  sample_.samples_dropped(counters_.samples_dropped.load());
  sample_.deadline_misses(counters_.deadline_misses.load());
  sample_.loop_overruns(counters_.loop_overruns.load());
  const auto latency = counters_.latency_us.summary();
  sample_.latency_p50_us(latency.p50);
  sample_.latency_p99_us(latency.p99);
  sample_.latency_max_us(latency.max);
  sample_.loop_jitter_p99_us(counters_.loop_jitter_us.summary().p99);
  std::string detail = counters_.detail();
  detail.resize(std::min<std::size_t>(detail.size(), 128));
  sample_.detail(detail);
  writer_.write(sample_);
}

void HealthPublisher::run() {
  auto next = std::chrono::steady_clock::now() + period_;
  std::unique_lock lock(wake_mutex_);
  while (!stopping_) {
    wake_.wait_until(lock, next, [this] { return stopping_ || state_changed_; });
    if (stopping_) break;
    const bool due = std::chrono::steady_clock::now() >= next;
    if (!due && !state_changed_) continue;  // spurious wake-up
    state_changed_ = false;
    lock.unlock();
    publish_now();
    lock.lock();
    if (due) next += period_;  // absolute schedule: no drift from publication time
  }
}

}  // namespace leanguard::dds
