#include "components/common/health/health_counters.hpp"

#include <utility>

namespace leanguard::health {

void HealthCounters::set_state(ProcessState state, std::string detail) {
  std::lock_guard lock(state_mutex_);
  const bool changed = state != state_;
  state_ = state;
  detail_ = std::move(detail);
  if (changed && observer_) observer_();
}

void HealthCounters::on_state_change(std::function<void()> observer) {
  std::lock_guard lock(state_mutex_);
  observer_ = std::move(observer);
}

ProcessState HealthCounters::state() const {
  std::lock_guard lock(state_mutex_);
  return state_;
}

std::string HealthCounters::detail() const {
  std::lock_guard lock(state_mutex_);
  return detail_;
}

}  // namespace leanguard::health
