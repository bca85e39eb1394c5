// Nearest-rank percentiles (the textbook definition: the smallest value with at least p of the
// observations at or below it), checked on data whose percentiles are known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "components/common/health/percentile_window.hpp"

using leanguard::health::PercentileWindow;

TEST(PercentileWindow, EmptyWindowReportsZeros) {
  PercentileWindow window(8);
  const auto s = window.summary();
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.p50, 0.0);
  EXPECT_EQ(s.max, 0.0);
}

TEST(PercentileWindow, OneToHundredShuffled) {
  std::vector<double> values;
  for (int i = 1; i <= 100; ++i) values.push_back(i);
  std::shuffle(values.begin(), values.end(), std::mt19937(7));
  PercentileWindow window(100);
  for (double v : values) window.record(v);
  const auto s = window.summary();
  EXPECT_EQ(s.count, 100u);
  EXPECT_EQ(s.p50, 50.0);
  EXPECT_EQ(s.p99, 99.0);
  EXPECT_EQ(s.max, 100.0);
}

TEST(PercentileWindow, KeepsOnlyTheNewestObservations) {
  PercentileWindow window(10);
  for (int i = 0; i < 10; ++i) window.record(1000.0);  // pushed out by what follows
  for (int i = 1; i <= 10; ++i) window.record(i);
  const auto s = window.summary();
  EXPECT_EQ(s.count, 10u);
  EXPECT_EQ(s.max, 10.0);
  EXPECT_EQ(s.p50, 5.0);
}

TEST(PercentileWindow, IgnoresNonFiniteValues) {
  PercentileWindow window(4);
  window.record(std::nan(""));
  window.record(INFINITY);
  window.record(2.0);
  EXPECT_EQ(window.summary().count, 1u);
  EXPECT_EQ(window.summary().max, 2.0);
}
