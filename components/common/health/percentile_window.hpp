#pragma once
// Percentiles over the most recent N observations (latency, loop jitter). Fixed capacity,
// allocated once: recording a value never allocates. Thread-safe, because the recording loop
// and the health publisher run in different threads.

#include <cstddef>
#include <mutex>
#include <vector>

namespace leanguard::health {

struct PercentileSummary {
  std::size_t count = 0;  // observations in the window
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

class PercentileWindow {
 public:
  explicit PercentileWindow(std::size_t capacity);

  void record(double value);
  // Nearest-rank percentiles of the window's contents; zeros when empty.
  PercentileSummary summary() const;

 private:
  mutable std::mutex mutex_;
  std::vector<double> values_;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  mutable std::vector<double> scratch_;
};

}  // namespace leanguard::health
