// tracking::VehicleTable: bounded by max_vehicles, a newcomer always gets a track (the least
// recently used one goes), idle tracks expire, and the configuration is checked.
#include "components/common/tracking/vehicle_table.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace leanguard::tracking {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

struct Track {
  int samples = 0;
};

TEST(VehicleTable, AFloodNeverKeepsANewcomerOut) {
  VehicleTable<Track> table;  // the default: 1024, the QoS profiles' max_instances
  std::vector<std::uint32_t> evicted;
  const auto on_evicted = [&](std::uint32_t id, Track&) { evicted.push_back(id); };
  for (std::uint32_t id = 1; id <= 1100; ++id)
    table.use(
        id, 0, [] { return Track{}; }, on_evicted);
  EXPECT_EQ(table.size(), 1024u);
  // The 76 oldest phantoms made room, oldest first.
  ASSERT_EQ(evicted.size(), 76u);
  for (std::uint32_t i = 0; i < 76; ++i) EXPECT_EQ(evicted[i], i + 1);
  const auto real = table.use(
      50000, 0, [] { return Track{}; }, on_evicted);
  ASSERT_NE(real.track, nullptr);
  EXPECT_TRUE(real.admitted);
  EXPECT_EQ(real.evicted, 77u);
  EXPECT_NE(table.find(50000), nullptr);
  EXPECT_EQ(table.evictions(), 77u);
}

TEST(VehicleTable, TheLeastRecentlyUsedGoesNotTheOldestCreated) {
  VehicleTableConfig c;
  c.max_vehicles = 3;
  VehicleTable<Track> table(c);
  for (std::uint32_t id = 1; id <= 3; ++id) table.use(id, 0, [] { return Track{}; });
  table.use(1, 0, [] { return Track{}; });  // 1 is active again
  const auto fourth = table.use(4, 0, [] { return Track{}; });
  EXPECT_EQ(fourth.evicted, 2u);
  EXPECT_NE(table.find(1), nullptr);
  EXPECT_EQ(table.find(2), nullptr);
}

TEST(VehicleTable, IdleTracksExpire) {
  VehicleTableConfig c;
  c.idle_expiry_s = 1.0;
  VehicleTable<Track> table(c);
  table.use(1, 0, [] { return Track{}; });
  table.use(2, kS / 2, [] { return Track{}; });
  std::vector<std::uint32_t> expired;
  const auto on_expired = [&](std::uint32_t id, Track&) { expired.push_back(id); };
  EXPECT_EQ(table.expire_idle(kS, on_expired), 0u);  // exactly the expiry: not beyond it
  EXPECT_EQ(table.expire_idle(kS + kS / 4, on_expired), 1u);
  EXPECT_EQ(expired, std::vector<std::uint32_t>{1});
  EXPECT_EQ(table.find(1), nullptr);
  EXPECT_NE(table.find(2), nullptr);
  // Used again, it is a newcomer.
  EXPECT_TRUE(table.use(1, 2 * kS, [] { return Track{}; }).admitted);
  EXPECT_EQ(table.expirations(), 1u);
}

// The instant a node sleeps until: expire_idle forgets nothing a nanosecond before it and the
// idlest track at it, for expiries that are not a whole number of nanoseconds too.
TEST(VehicleTable, NextExpiryIsTheFirstInstantExpireIdleForgets) {
  for (const double expiry_s : {1.0, 0.3, 1e-9 * 7.5}) {
    VehicleTableConfig c;
    c.idle_expiry_s = expiry_s;
    VehicleTable<Track> table(c);
    EXPECT_EQ(table.next_expiry_ns(), VehicleTable<Track>::kNever);
    table.use(2, 40 * kS, [] { return Track{}; });
    table.use(1, 30 * kS, [] { return Track{}; });
    const std::int64_t due_ns = table.next_expiry_ns();
    EXPECT_EQ(due_ns, table.expiry_ns(30 * kS));
    EXPECT_EQ(table.expire_idle(due_ns - 1), 0u) << expiry_s;
    EXPECT_EQ(table.expire_idle(due_ns), 1u) << expiry_s;
    EXPECT_EQ(table.find(1), nullptr);
    EXPECT_EQ(table.next_expiry_ns(), table.expiry_ns(40 * kS));
  }
}

TEST(VehicleTable, RefusesAConfigurationOutsideItsBounds) {
  VehicleTableConfig c;
  c.max_vehicles = 0;
  EXPECT_THROW(VehicleTable<Track>{c}, std::invalid_argument);
  c.max_vehicles = kMaxInstances + 1;
  EXPECT_THROW(VehicleTable<Track>{c}, std::invalid_argument);
  c = {};
  c.idle_expiry_s = 0.0;
  EXPECT_THROW(VehicleTable<Track>{c}, std::invalid_argument);
  c.idle_expiry_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(VehicleTable<Track>{c}, std::invalid_argument);
}

}  // namespace
}  // namespace leanguard::tracking
