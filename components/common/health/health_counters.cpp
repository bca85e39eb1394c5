#include "components/common/health/health_counters.hpp"

#include <utility>

namespace leanguard::health {

void HealthCounters::set_state(ProcessState state, std::string detail) {
  std::lock_guard lock(state_mutex_);
  state_ = state;
  detail_ = std::move(detail);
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
