#include "components/common/health/health_counters.hpp"

#include <algorithm>
#include <utility>

namespace leanguard::health {

void HealthCounters::apply_locked(ProcessState asked) {
  const ProcessState before = state_;
  asked_ = asked;
  // A cause turns RUNNING (and an explicit DEGRADED) into DEGRADED with the causes as detail;
  // STARTING and STOPPING say what the process is doing and stand as they are.
  if (!causes_.empty() && (asked == ProcessState::kRunning || asked == ProcessState::kDegraded)) {
    state_ = ProcessState::kDegraded;
    detail_.clear();
    for (const auto& [key, text] : causes_) {
      if (!detail_.empty()) detail_ += "; ";
      detail_ += text;
    }
  } else {
    state_ = asked;
    detail_ = asked_detail_;
  }
  if (state_ != before && observer_) observer_();
}

void HealthCounters::set_state(ProcessState state, std::string detail) {
  std::lock_guard lock(state_mutex_);
  if (state == ProcessState::kStopping) causes_.clear();
  asked_detail_ = std::move(detail);
  apply_locked(state);
}

void HealthCounters::set_degraded_cause(const std::string& key, std::string text) {
  std::lock_guard lock(state_mutex_);
  if (asked_ == ProcessState::kStopping) return;
  auto it = std::find_if(causes_.begin(), causes_.end(),
                         [&](const auto& cause) { return cause.first == key; });
  if (it != causes_.end()) {
    it->second = std::move(text);
  } else {
    causes_.emplace_back(key, std::move(text));
  }
  apply_locked(asked_);
}

void HealthCounters::clear_degraded_cause(const std::string& key) {
  std::lock_guard lock(state_mutex_);
  auto it = std::find_if(causes_.begin(), causes_.end(),
                         [&](const auto& cause) { return cause.first == key; });
  if (it == causes_.end()) return;
  causes_.erase(it);
  apply_locked(asked_);
}

bool HealthCounters::has_degraded_cause(const std::string& key) const {
  std::lock_guard lock(state_mutex_);
  return std::any_of(causes_.begin(), causes_.end(),
                     [&](const auto& cause) { return cause.first == key; });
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
