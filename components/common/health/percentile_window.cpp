#include "components/common/health/percentile_window.hpp"

#include <algorithm>
#include <cmath>

namespace leanguard::health {

PercentileWindow::PercentileWindow(std::size_t capacity)
    : values_(std::max<std::size_t>(capacity, 1), 0.0), scratch_(values_.size(), 0.0) {}

void PercentileWindow::record(double value) {
  if (!std::isfinite(value)) return;  // a NaN would poison every percentile after it
  std::lock_guard lock(mutex_);
  values_[next_] = value;
  next_ = (next_ + 1) % values_.size();
  count_ = std::min(count_ + 1, values_.size());
}

PercentileSummary PercentileWindow::summary() const {
  std::lock_guard lock(mutex_);
  PercentileSummary result;
  result.count = count_;
  if (count_ == 0) return result;
  scratch_.assign(values_.begin(), values_.begin() + static_cast<std::ptrdiff_t>(count_));
  std::sort(scratch_.begin(), scratch_.end());
  // Nearest rank: the smallest value with at least p of the observations at or below it.
  const auto rank = [&](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(count_)));
    return scratch_[std::clamp<std::size_t>(k, 1, count_) - 1];
  };
  result.p50 = rank(0.50);
  result.p99 = rank(0.99);
  result.max = scratch_.back();
  return result;
}

}  // namespace leanguard::health
