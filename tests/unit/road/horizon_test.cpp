// Horizon: absolute s grid, bit-identical overlaps, bounds, and contents from the road.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "components/road/horizon.hpp"
#include "components/road/road_yaml.hpp"
#include "test_support.hpp"

namespace leanguard::road {
namespace {

using testing::source_path;

Road mountain() {
  return load_road_yaml(source_path("config/roads/mountain_pass.yaml"));
}

bool bit_equal(const HorizonSample& a, const HorizonSample& b) {
  return std::memcmp(&a, &b, sizeof(HorizonSample)) == 0;
}

TEST(Horizon, TwoHorizonsAgreeBitForBitOnTheirOverlap) {
  const Road road = mountain();
  for (const double ds : {1.0, 0.5, 0.3}) {
    HorizonConfig config;
    config.ds_m = ds;
    config.length_m = 300.0;
    // Two vehicles (or one vehicle at two times), at unrelated positions.
    const Horizon early = build_horizon(road, 837.123, config);
    const Horizon late = build_horizon(road, 991.87, config);
    ASSERT_LT(late.first_index,
              early.first_index + static_cast<std::int64_t>(early.samples.size()));
    int overlap = 0;
    for (std::size_t i = 0; i < late.samples.size(); ++i) {
      const std::int64_t k = late.first_index + static_cast<std::int64_t>(i);
      const std::int64_t j = k - early.first_index;
      if (j < 0 || j >= static_cast<std::int64_t>(early.samples.size())) continue;
      ASSERT_TRUE(bit_equal(late.samples[i], early.samples[static_cast<std::size_t>(j)]))
          << "ds=" << ds << " k=" << k;
      ++overlap;
    }
    EXPECT_GT(overlap, static_cast<int>(100.0 / ds));
  }
}

TEST(Horizon, SamplesSitOnTheAbsoluteGridFromBehindTheVehicle) {
  const Road road = mountain();
  const Horizon h = build_horizon(road, 837.6, {});
  EXPECT_EQ(h.first_index, 837);
  EXPECT_EQ(h.samples.size(), 301u);
  for (std::size_t i = 0; i < h.samples.size(); ++i) {
    EXPECT_EQ(h.samples[i].s_m, static_cast<double>(h.first_index + static_cast<std::int64_t>(i)));
  }
  EXPECT_FALSE(h.reaches_road_end);
  EXPECT_LE(h.s_begin_m(), 837.6);
  EXPECT_GE(h.s_end_m(), 837.6 + 299.0);
}

TEST(Horizon, StopsAtTheRoadEnd) {
  const Road road = load_road_yaml(source_path("config/roads/straight_circle_r60.yaml"));
  const Horizon h = build_horizon(road, 250.0, {});
  EXPECT_TRUE(h.reaches_road_end);
  EXPECT_LE(h.s_end_m(), road.length_m());
  EXPECT_GT(h.s_end_m(), road.length_m() - 1.0);
  EXPECT_THROW(build_horizon(road, road.length_m() + 5.0, {}), std::out_of_range);
}

TEST(Horizon, CarriesTheRoadsProfiles) {
  const Road road = load_road_yaml(source_path("config/roads/straight_circle_r60_bank5.yaml"));
  const Horizon h = build_horizon(road, 0.0, {});
  const HorizonSample& in_bend = h.samples[150];
  EXPECT_EQ(in_bend.s_m, 150.0);
  EXPECT_NEAR(in_bend.curvature_1pm, 1.0 / 60.0, 1e-15);
  EXPECT_NEAR(in_bend.bank_rad, -5.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_NEAR(in_bend.speed_limit_mps, 80.0 / 3.6, 1e-12);
  EXPECT_DOUBLE_EQ(in_bend.mu_x, 0.8);
  EXPECT_DOUBLE_EQ(in_bend.width_m, 3.5);
  EXPECT_EQ(h.samples[50].curvature_1pm, 0.0);
}

TEST(Horizon, ConfigIsBoundedByTheWireSequence) {
  EXPECT_NO_THROW(validate({}));
  EXPECT_NO_THROW(validate({0.5, 511.0, 1024}));
  EXPECT_THROW(validate({0.25, 300.0, 1024}), std::invalid_argument);  // 1201 samples
  EXPECT_THROW(validate({0.0, 300.0, 1024}), std::invalid_argument);
  EXPECT_THROW(validate({1.0, -1.0, 1024}), std::invalid_argument);
  EXPECT_THROW(validate({std::nan(""), 300.0, 1024}), std::invalid_argument);
}

// Reach at speed, against the stopping distance u t + u^2 / (2 a) written out here.
TEST(Horizon, ReachAtSpeedIsTheStoppingDistanceWithinTheWireBound) {
  HorizonConfig fixed;  // no reach: half the fixed length, the fixed length
  EXPECT_DOUBLE_EQ(required_reach_m(fixed, 40.0), 150.0);
  EXPECT_DOUBLE_EQ(horizon_length_m(fixed, 40.0), 300.0);

  HorizonConfig c;
  c.reach_reaction_time_s = 3.0;
  c.reach_deceleration_mps2 = 2.5;
  for (double u : {0.0, 10.0, 20.0, 30.0, 40.0, 45.0, 60.0, 150.0}) {
    const double stop = u * 3.0 + u * u / 5.0;
    const double longest = 1023.0;
    const double reach = std::min(std::max(150.0, stop), longest * 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(required_reach_m(c, u), reach) << u;
    EXPECT_DOUBLE_EQ(required_reach_m(c, -u), reach) << u;  // reversing: the same distance
    EXPECT_DOUBLE_EQ(horizon_length_m(c, u), std::min(std::max(300.0, 1.5 * reach), longest)) << u;
    EXPECT_NO_THROW(validate({c.ds_m, horizon_length_m(c, u), c.max_samples}));
  }
  HorizonConfig bad = c;
  bad.reach_deceleration_mps2 = -1.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad.reach_deceleration_mps2 = std::nan("");
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

}  // namespace
}  // namespace leanguard::road
