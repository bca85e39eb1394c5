// RoadMapCore in-process: every state answered (same seq, s within 1 mm), horizon at the first
// match and at half use, absolute grid, bounded size, off-map answers all zero, invalid
// samples dropped without touching the track, vehicles independent of each other.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "components/road/road_file.hpp"
#include "components/road_map/road_map_core.hpp"

namespace leanguard::road_map {
namespace {

std::shared_ptr<const road::Road> load(const char* name) {
  return std::make_shared<const road::Road>(
      road::load_road_file(std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/roads/" + name));
}

const std::shared_ptr<const road::Road>& mountain() {
  static const auto road = load("mountain_pass.yaml");
  return road;
}

// A state at a known (s, lateral offset) of the driving lane.
StateSample state_at(const road::Road& road, std::uint32_t vehicle, std::uint64_t seq, double s_m,
                     double offset_m = 0.0, double heading_error_rad = 0.0) {
  const road::CurvePoint lane = road.lane(s_m);
  StateSample s;
  s.vehicle_id = vehicle;
  s.seq = seq;
  s.source_stamp.sim_time_s = 0.01 * static_cast<double>(seq);
  s.x_m = lane.x_m - offset_m * std::sin(lane.heading_rad);
  s.y_m = lane.y_m + offset_m * std::cos(lane.heading_rad);
  s.yaw_rad = lane.heading_rad + heading_error_rad;
  s.speed_mps = 15.0;
  s.roll_rad = 0.2;
  return s;
}

using fields::same_bits;

void expect_same_sample(const road::HorizonSample& a, const road::HorizonSample& b) {
  EXPECT_TRUE(same_bits(a.s_m, b.s_m));
  EXPECT_TRUE(same_bits(a.curvature_1pm, b.curvature_1pm));
  EXPECT_TRUE(same_bits(a.dcurvature_ds_1pm2, b.dcurvature_ds_1pm2));
  EXPECT_TRUE(same_bits(a.bank_rad, b.bank_rad));
  EXPECT_TRUE(same_bits(a.grade_rad, b.grade_rad));
  EXPECT_TRUE(same_bits(a.mu_x, b.mu_x));
  EXPECT_TRUE(same_bits(a.mu_y, b.mu_y));
  EXPECT_TRUE(same_bits(a.speed_limit_mps, b.speed_limit_mps));
  EXPECT_TRUE(same_bits(a.width_m, b.width_m));
}

TEST(RoadMapCore, EveryStateAnsweredWithItsSeqAndTheRoadAtS) {
  RoadMapCore core(mountain());
  const road::Road& road = *mountain();
  std::uint64_t seq = 0;
  for (double s = 2.0; s < 2400.0; s += 0.7) {
    const double offset = 0.8 * std::sin(s / 30.0);
    const StepResult r = core.process(state_at(road, 7, ++seq, s, offset, 0.05));
    ASSERT_TRUE(r.accepted());
    ASSERT_TRUE(r.position.on_map()) << "s " << s;
    EXPECT_EQ(r.position.vehicle_id, 7u);
    EXPECT_EQ(r.position.seq, seq);
    EXPECT_NEAR(r.position.s_m, s, 1e-3);
    EXPECT_NEAR(r.position.lateral_offset_m, offset, 1e-3);
    EXPECT_NEAR(r.position.heading_error_rad, 0.05, 1e-6);
    // The road quantities are the horizon's own evaluation at the matched s.
    const road::HorizonSample at = road::horizon_sample(road, r.position.s_m);
    EXPECT_TRUE(same_bits(r.position.curvature_1pm, at.curvature_1pm));
    EXPECT_TRUE(same_bits(r.position.bank_rad, at.bank_rad));
    EXPECT_TRUE(same_bits(r.position.mu_y_map, at.mu_y));
    EXPECT_TRUE(same_bits(r.position.speed_limit_mps, at.speed_limit_mps));
    EXPECT_GT(r.position.road_width_m, 0.0);
    EXPECT_GE(r.position.horizon_seq, 1u);
  }
  EXPECT_EQ(core.vehicle_count(), 1u);
}

TEST(RoadMapCore, HorizonAtFirstMatchAndAtHalfUse) {
  CoreConfig config;
  config.horizon.ds_m = 1.0;
  config.horizon.length_m = 300.0;
  RoadMapCore core(mountain(), config);
  const road::Road& road = *mountain();

  const StepResult first = core.process(state_at(road, 1, 1, 12.34));
  ASSERT_TRUE(first.horizon.has_value());
  EXPECT_EQ(first.horizon->horizon_seq, 1u);
  EXPECT_EQ(first.position.horizon_seq, 1u);
  EXPECT_EQ(first.horizon->horizon.first_index, 12);
  EXPECT_EQ(first.horizon->horizon.samples.size(), 301u);
  EXPECT_EQ(first.horizon->seq, 1u);
  EXPECT_DOUBLE_EQ(first.horizon->road_length_m, road.length_m());

  // Step 0.1 m: the next horizon comes with the first state at or past s_begin + 150 m.
  double begin = first.horizon->horizon.s_begin_m();
  double end = first.horizon->horizon.s_end_m();
  double previous_s = 12.34;
  std::uint64_t seq = 1;
  std::uint64_t expected_seq = 1;
  int horizons = 0;
  for (double s = 12.44; s < 1500.0; s += 0.1) {
    const StepResult r = core.process(state_at(road, 1, ++seq, s));
    ASSERT_TRUE(r.position.on_map());
    const double half = begin + 0.5 * (end - begin);
    if (r.position.s_m >= half) {
      ASSERT_TRUE(r.horizon.has_value()) << "no horizon at s " << r.position.s_m;
      EXPECT_LT(previous_s, half);
      EXPECT_EQ(r.horizon->horizon_seq, ++expected_seq);
      EXPECT_EQ(r.horizon->seq, seq);
      begin = r.horizon->horizon.s_begin_m();
      end = r.horizon->horizon.s_end_m();
      EXPECT_LE(begin, r.position.s_m);
      EXPECT_GT(begin, r.position.s_m - config.horizon.ds_m);
      ++horizons;
    } else {
      EXPECT_FALSE(r.horizon.has_value()) << "early horizon at s " << r.position.s_m;
    }
    EXPECT_EQ(r.position.horizon_seq, expected_seq);
    previous_s = r.position.s_m;
  }
  EXPECT_GE(horizons, 9);
}

TEST(RoadMapCore, HorizonsOnTheAbsoluteGridAgreeBitForBitOnTheirOverlap) {
  for (const double ds : {1.0, 0.5, 0.3, 0.25}) {
    CoreConfig config;
    config.horizon.ds_m = ds;
    config.horizon.length_m = 200.0;
    RoadMapCore core(mountain(), config);
    std::vector<road::Horizon> got;
    std::uint64_t seq = 0;
    for (double s = 3.3; s < 1200.0; s += 0.37) {
      const StepResult r = core.process(state_at(*mountain(), 1, ++seq, s));
      if (r.horizon) got.push_back(r.horizon->horizon);
    }
    ASSERT_GE(got.size(), 5u);
    for (std::size_t h = 0; h < got.size(); ++h) {
      const road::Horizon& horizon = got[h];
      EXPECT_EQ(horizon.samples.size(), static_cast<std::size_t>(std::floor(200.0 / ds)) + 1);
      for (std::size_t i = 0; i < horizon.samples.size(); ++i) {
        EXPECT_TRUE(same_bits(
            horizon.samples[i].s_m,
            static_cast<double>(horizon.first_index + static_cast<std::int64_t>(i)) * ds));
      }
      if (h == 0) continue;
      const road::Horizon& before = got[h - 1];
      const std::int64_t overlap_first = horizon.first_index;
      const std::int64_t overlap_last =
          before.first_index + static_cast<std::int64_t>(before.samples.size()) - 1;
      ASSERT_GT(overlap_last - overlap_first, 0) << "half-use trigger leaves an overlap";
      for (std::int64_t k = overlap_first; k <= overlap_last; ++k) {
        expect_same_sample(before.samples[static_cast<std::size_t>(k - before.first_index)],
                           horizon.samples[static_cast<std::size_t>(k - horizon.first_index)]);
      }
    }
  }
}

TEST(RoadMapCore, HorizonSizeIsBoundedAndStopsAtTheRoadEnd) {
  CoreConfig config;
  config.horizon.max_samples = 1024;
  config.horizon.ds_m = 1.0;
  config.horizon.length_m = 1023.0;  // exactly 1024 samples
  EXPECT_NO_THROW(RoadMapCore(mountain(), config));
  config.horizon.length_m = 1024.0;  // 1025
  EXPECT_THROW(RoadMapCore(mountain(), config), std::invalid_argument);
  config.horizon.ds_m = 0.5;
  config.horizon.length_m = 511.9;  // 1024
  RoadMapCore core(mountain(), config);
  std::uint64_t seq = 0;
  int horizons = 0;
  bool reached_end = false;
  int horizons_after_end = 0;
  for (double s = 0.0; s <= mountain()->length_m(); s += 0.5) {
    const StepResult r = core.process(state_at(*mountain(), 3, ++seq, s));
    ASSERT_TRUE(r.position.on_map());
    if (!r.horizon) continue;
    ++horizons;
    if (reached_end) ++horizons_after_end;
    EXPECT_LE(r.horizon->horizon.samples.size(), 1024u);
    EXPECT_LE(r.horizon->horizon.s_end_m(), mountain()->length_m());
    reached_end = reached_end || r.horizon->horizon.reaches_road_end;
  }
  EXPECT_TRUE(reached_end);
  // A horizon that already reaches the road's end is not resent in ever shorter copies.
  EXPECT_EQ(horizons_after_end, 0);
  EXPECT_GE(horizons, 8);
}

// At speed every position still has the stopping distance of the reach ahead inside the
// newest horizon (u t + u^2 / (2 a), written out here), on a ride over the whole road.
TEST(RoadMapCore, AtSpeedTheHorizonKeepsTheStoppingDistanceAhead) {
  CoreConfig config;
  config.horizon.reach_reaction_time_s = 3.0;
  config.horizon.reach_deceleration_mps2 = 2.5;
  RoadMapCore core(mountain(), config);
  const road::Road& road = *mountain();
  std::uint64_t seq = 0;
  int horizons = 0;
  for (double speed : {20.0, 35.0, 45.0}) {
    core.forget(1);
    double end = 0.0;
    for (double s = 1.0; s < road.length_m(); s += speed * 0.005) {
      StateSample st = state_at(road, 1, ++seq, s);
      st.speed_mps = speed;
      const StepResult r = core.process(st);
      ASSERT_TRUE(r.position.on_map());
      if (r.horizon) {
        ++horizons;
        end = r.horizon->horizon.s_end_m();
        if (r.horizon->horizon.reaches_road_end) end = road.length_m();
      }
      const double stop = speed * 3.0 + speed * speed / 5.0;
      EXPECT_GE(end - r.position.s_m, std::min(stop, road.length_m() - r.position.s_m) - 1.0)
          << "speed " << speed << " at s " << r.position.s_m;
      if (::testing::Test::HasFailure()) return;
    }
  }
  EXPECT_GT(horizons, 10);
}

TEST(RoadMapCore, OffMapAnswersCarryZerosAndKeepTheHorizonSeq) {
  RoadMapCore core(mountain());
  const road::Road& road = *mountain();
  ASSERT_TRUE(core.process(state_at(road, 5, 1, 50.0)).position.on_map());
  // 30 m beside the lane: off the map, every road field zero, no horizon.
  const StepResult off = core.process(state_at(road, 5, 2, 50.5, 30.0));
  ASSERT_TRUE(off.accepted());
  EXPECT_FALSE(off.position.on_map());
  EXPECT_EQ(off.position.off_map_reason, road::OffMapReason::kTooFarLateral);
  EXPECT_EQ(off.position.seq, 2u);
  EXPECT_FALSE(off.horizon.has_value());
  EXPECT_EQ(off.position.horizon_seq, 1u);
  for (double v : {off.position.s_m, off.position.lateral_offset_m, off.position.heading_error_rad,
                   off.position.curvature_1pm, off.position.dcurvature_1pm2, off.position.bank_rad,
                   off.position.grade_rad, off.position.mu_x_map, off.position.mu_y_map,
                   off.position.speed_limit_mps, off.position.road_width_m}) {
    EXPECT_EQ(v, 0.0);
  }
  // Far from any road: a new vehicle is off the map from its first sample, with no horizon.
  StateSample nowhere = state_at(road, 6, 1, 10.0);
  nowhere.x_m += 5000.0;
  const StepResult lost = core.process(nowhere);
  EXPECT_FALSE(lost.position.on_map());
  EXPECT_EQ(lost.position.horizon_seq, 0u);
  EXPECT_FALSE(lost.horizon.has_value());
  // Back on the lane, the track resumes; the first vehicle's horizon still covers it.
  const StepResult back = core.process(state_at(road, 5, 3, 51.0));
  EXPECT_TRUE(back.position.on_map());
  EXPECT_NEAR(back.position.s_m, 51.0, 1e-3);
  EXPECT_FALSE(back.horizon.has_value());
}

TEST(RoadMapCore, InvalidSamplesAreDroppedAndLeaveNoTrace) {
  RoadMapCore core(mountain());
  const road::Road& road = *mountain();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* field;
    DropReason reason;
    void (*spoil)(StateSample&, double, double);
  };
  const Case cases[] = {
      {"x_m", DropReason::kNonFinite, [](StateSample& s, double n, double) { s.x_m = n; }},
      {"y_m", DropReason::kNonFinite, [](StateSample& s, double, double i) { s.y_m = -i; }},
      {"yaw_rad", DropReason::kNonFinite, [](StateSample& s, double n, double) { s.yaw_rad = n; }},
      {"source_sim_time_s", DropReason::kNonFinite,
       [](StateSample& s, double n, double) { s.source_stamp.sim_time_s = n; }},
      {"steer_rad", DropReason::kNonFinite,
       [](StateSample& s, double, double i) { s.steer_rad = i; }},
      {"speed_mps", DropReason::kOutOfRange,
       [](StateSample& s, double, double) { s.speed_mps = 150.5; }},
      {"speed_mps", DropReason::kOutOfRange,
       [](StateSample& s, double, double) { s.speed_mps = -200.0; }},
      {"roll_rad", DropReason::kOutOfRange,
       [](StateSample& s, double, double) { s.roll_rad = 3.2; }},
      {"chest_lean_rad", DropReason::kOutOfRange,
       [](StateSample& s, double, double) { s.chest_lean_rad = -4.0; }},
      {"ay_mps2", DropReason::kOutOfRange, [](StateSample& s, double, double) { s.ay_mps2 = 1e3; }},
      {"x_m", DropReason::kOutOfRange, [](StateSample& s, double, double) { s.x_m = 1e300; }},
  };
  std::uint64_t seq = 0;
  for (const Case& c : cases) {
    // For a vehicle never seen before: dropped, not tracked.
    StateSample fresh = state_at(road, 100, ++seq, 20.0);
    c.spoil(fresh, nan, inf);
    const StepResult r = core.process(fresh);
    EXPECT_EQ(r.dropped, c.reason) << c.field;
    ASSERT_NE(r.invalid_field, nullptr);
    EXPECT_STREQ(r.invalid_field, c.field);
    EXPECT_FALSE(r.horizon.has_value());
    EXPECT_EQ(core.vehicle_count(), 0u);
  }
  // For a tracked vehicle: the track and horizon are untouched, the next valid state matches
  // exactly as if the bad one never came.
  RoadMapCore reference(mountain());
  seq = 0;
  for (double s = 10.0; s < 400.0; s += 1.3) {
    ++seq;
    const StateSample good = state_at(road, 1, seq, s);
    const StepResult want = reference.process(good);
    if (seq % 7 == 0) {
      StateSample bad = good;
      cases[seq % std::size(cases)].spoil(bad, nan, inf);
      EXPECT_FALSE(core.process(bad).accepted());
    }
    const StepResult got = core.process(good);
    ASSERT_TRUE(got.accepted());
    EXPECT_TRUE(same_bits(got.position.s_m, want.position.s_m));
    EXPECT_EQ(got.position.horizon_seq, want.position.horizon_seq);
    EXPECT_EQ(got.horizon.has_value(), want.horizon.has_value());
  }
  EXPECT_EQ(core.vehicle_count(), 1u);
  // Limits are inclusive: the largest legal magnitudes pass.
  StateSample edge = state_at(road, 1, ++seq, 400.5);
  edge.speed_mps = 150.0;
  edge.roll_rad = -3.141592653589793;
  EXPECT_TRUE(core.process(edge).accepted());
}

TEST(RoadMapCore, VehiclesAreIndependent) {
  const road::Road& road = *mountain();
  RoadMapCore together(mountain());
  RoadMapCore alone(mountain());
  std::map<std::uint32_t, std::uint64_t> horizons;
  // Vehicle 1 starts at 5 m at 1 m per step, vehicle 2 at 900 m (past the hairpin) at 2 m per
  // step, vehicle 3 stays off the map; interleaved sample by sample.
  for (std::uint64_t k = 1; k <= 600; ++k) {
    const StateSample a = state_at(road, 1, k, 5.0 + static_cast<double>(k));
    const StateSample b = state_at(road, 2, k, 900.0 + 2.0 * static_cast<double>(k), -0.5);
    StateSample c = state_at(road, 3, k, 100.0);
    c.y_m += 500.0;
    const StepResult ra = together.process(a);
    const StepResult rb = together.process(b);
    const StepResult rc = together.process(c);
    const StepResult solo = alone.process(a);
    ASSERT_TRUE(ra.position.on_map() && rb.position.on_map());
    EXPECT_FALSE(rc.position.on_map());
    EXPECT_NEAR(rb.position.s_m, 900.0 + 2.0 * static_cast<double>(k), 1e-3);
    EXPECT_TRUE(same_bits(ra.position.s_m, solo.position.s_m));
    EXPECT_EQ(ra.position.horizon_seq, solo.position.horizon_seq);
    ASSERT_EQ(ra.horizon.has_value(), solo.horizon.has_value());
    if (ra.horizon) {
      EXPECT_EQ(ra.horizon->horizon.first_index, solo.horizon->horizon.first_index);
      EXPECT_EQ(ra.horizon->vehicle_id, 1u);
      EXPECT_EQ(ra.horizon->horizon_seq, ++horizons[1]);
    }
    if (rb.horizon) {
      EXPECT_EQ(rb.horizon->vehicle_id, 2u);
      EXPECT_EQ(rb.horizon->horizon_seq, ++horizons[2]);
    }
  }
  EXPECT_EQ(together.vehicle_count(), 3u);
  EXPECT_GE(horizons[1], 4u);
  EXPECT_GE(horizons[2], 7u);
  together.forget(3);
  EXPECT_EQ(together.vehicle_count(), 2u);
}

constexpr std::uint64_t kPlant = 0x5eed;
constexpr std::uint64_t kRestartedPlant = 0x7e57a27;
constexpr std::uint64_t kForgedSeq = 1'000'000'000;

StateSample state_of(std::uint64_t incarnation, std::uint32_t vehicle, std::uint64_t seq,
                     double s_m) {
  StateSample s = state_at(*mountain(), vehicle, seq, s_m);
  s.incarnation = incarnation;
  return s;
}

TEST(RoadMapCore, AForgedHighSeqFromTheSameWriterIsDroppedAndTheRideGoesOn) {
  RoadMapCore core(mountain());
  std::uint64_t seq = 0;
  double s = 30.0;
  for (; seq < 50; s += 0.2) ASSERT_TRUE(core.process(state_of(kPlant, 1, ++seq, s)).accepted());
  const StepResult forged = core.process(state_of(kPlant, 1, kForgedSeq, s));
  EXPECT_EQ(forged.dropped, DropReason::kImplausibleSeq);
  EXPECT_STREQ(forged.invalid_field, "source_seq");
  // Every later state of the real writer is answered with its own seq and incarnation, and the
  // forged one started nothing over (no horizon beyond the half-use trigger).
  for (; seq < 100; s += 0.2) {
    const StepResult r = core.process(state_of(kPlant, 1, ++seq, s));
    ASSERT_TRUE(r.accepted()) << seq;
    EXPECT_EQ(r.position.seq, seq);
    EXPECT_EQ(r.position.incarnation, kPlant);
    EXPECT_FALSE(r.horizon.has_value());
  }
  // A repeat and an older seq are stale, not answered twice.
  EXPECT_EQ(core.process(state_of(kPlant, 1, seq, s)).dropped, DropReason::kStaleSeq);
  EXPECT_EQ(core.process(state_of(kPlant, 1, seq - 3, s)).dropped, DropReason::kStaleSeq);
}

TEST(RoadMapCore, ARestartedPlantIsServedAtOnceWithAHorizonOfItsOwn) {
  RoadMapCore core(mountain());
  std::uint64_t seq = 0;
  std::uint64_t horizons = 0;
  for (double s = 30.0; seq < 400; s += 0.5) {
    const StepResult r = core.process(state_of(kPlant, 1, ++seq, s));
    if (r.horizon) horizons = r.horizon->horizon_seq;
  }
  // The forged sample first, then the new plant from seq 1 at the road's start.
  EXPECT_FALSE(core.process(state_of(kPlant, 1, kForgedSeq, 230.0)).accepted());
  const StepResult first = core.process(state_of(kRestartedPlant, 1, 1, 5.0));
  ASSERT_TRUE(first.accepted());
  EXPECT_EQ(first.position.seq, 1u);
  EXPECT_EQ(first.position.incarnation, kRestartedPlant);
  EXPECT_NEAR(first.position.s_m, 5.0, 1e-3);
  ASSERT_TRUE(first.horizon.has_value());
  EXPECT_EQ(first.horizon->horizon_seq, horizons + 1);  // counting on: never an old one's number
  EXPECT_EQ(first.position.horizon_seq, horizons + 1);
  EXPECT_TRUE(core.process(state_of(kRestartedPlant, 1, 2, 5.1)).accepted());
}

TEST(RoadMapCore, AFloodOfVehicleIdsNeverRefusesARealVehicle) {
  RoadMapCore core(mountain());  // the default table: 1024 vehicles
  for (std::uint32_t v = 1; v <= 1100; ++v)
    ASSERT_TRUE(core.process(state_of(0x0bad, 100000 + v, 1, 30.0)).accepted());
  EXPECT_EQ(core.vehicle_count(), 1024u);
  const StepResult real = core.process(state_of(kPlant, 7, 1, 40.0));
  ASSERT_TRUE(real.accepted());
  EXPECT_TRUE(real.position.on_map());
  EXPECT_TRUE(real.horizon.has_value());
  EXPECT_EQ(core.vehicle_count(), 1024u);
  EXPECT_EQ(core.evictions(), 1101u - 1024u);
  // Served on: the flood evicted the oldest phantoms, not the newest vehicle.
  const StepResult next = core.process(state_of(kPlant, 7, 2, 40.1));
  ASSERT_TRUE(next.accepted());
  EXPECT_FALSE(next.horizon.has_value());
}

TEST(RoadMapCore, IdleVehiclesExpire) {
  CoreConfig config;
  config.vehicles.idle_expiry_s = 1.0;
  RoadMapCore core(mountain(), config);
  constexpr std::int64_t kS = 1'000'000'000;
  core.process(state_of(kPlant, 1, 1, 30.0), 0);
  core.process(state_of(kPlant, 2, 1, 30.0), kS / 2);
  EXPECT_EQ(core.expire_idle(kS + kS / 4), 1u);
  EXPECT_EQ(core.vehicle_count(), 1u);
  // Vehicle 1 is new again: its horizons count from 1.
  const StepResult back = core.process(state_of(kPlant, 1, 2, 30.2), 2 * kS);
  ASSERT_TRUE(back.horizon.has_value());
  EXPECT_EQ(back.horizon->horizon_seq, 1u);
  EXPECT_EQ(core.expirations(), 1u);
}

TEST(RoadMapCore, RejectsBadConstruction) {
  EXPECT_THROW(RoadMapCore(nullptr), std::invalid_argument);
  CoreConfig config;
  config.horizon.ds_m = 0.0;
  EXPECT_THROW(RoadMapCore(mountain(), config), std::invalid_argument);
  config = {};
  config.match.search_step_m = -1.0;
  EXPECT_THROW(RoadMapCore(mountain(), config), std::invalid_argument);
}

}  // namespace
}  // namespace leanguard::road_map
