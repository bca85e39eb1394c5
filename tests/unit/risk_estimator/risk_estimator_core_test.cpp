// RiskEstimatorCore: the join of state and position in either order, the horizon a position
// names, the horizon status marks, dropped and counted invalid samples, independent vehicles,
// the risk library's answer to the bit, and never a non-finite number out.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "components/risk/horizon_adapter.hpp"
#include "components/risk_estimator/risk_estimator_core.hpp"
#include "components/risk_estimator/road_inputs.hpp"
#include "components/road/road_file.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"

namespace leanguard::risk_estimator {
namespace {

const std::string kSource = LEANGUARD_TEST_SOURCE_DIR;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::shared_ptr<const risk::RiskVehicle> vehicle(const std::string& name) {
  return std::make_shared<const risk::RiskVehicle>(
      model::load_vehicle_parameters(kSource + "/config/vehicles/" + name + ".yaml"));
}

CoreConfig config() {
  CoreConfig c;
  c.vehicle = vehicle("sport_tourer");
  c.preview_length_m = 150.0;
  return c;
}

StateSample state(std::uint32_t id, std::uint64_t seq, double speed_mps = 20.0) {
  StateSample s;
  s.vehicle_id = id;
  s.seq = seq;
  s.source_stamp = {0.01 * static_cast<double>(seq), 1000 + static_cast<std::int64_t>(seq),
                    2000 + static_cast<std::int64_t>(seq)};
  s.speed_mps = speed_mps;
  s.ax_mps2 = -0.5;
  s.roll_rad = 0.2;
  s.chest_lean_rad = 0.02;
  s.chest_lean_rate_radps = 0.01;
  return s;
}

PositionSample position(std::uint32_t id, std::uint64_t seq, double s_m,
                        std::uint64_t horizon_seq = 1) {
  PositionSample p;
  p.vehicle_id = id;
  p.seq = seq;
  p.s_m = s_m;
  p.curvature_1pm = 1.0 / 200.0;
  p.dcurvature_1pm2 = 1e-5;
  p.bank_rad = 0.02;
  p.mu_x_map = 0.9;
  p.mu_y_map = 0.8;
  p.horizon_seq = horizon_seq;
  return p;
}

// A straight into a 60 m left circle at mu 0.6 on a 1 m grid from first_index.
HorizonInput horizon(std::uint32_t id, std::uint64_t horizon_seq, std::int64_t first_index,
                     std::size_t count) {
  HorizonInput h;
  h.vehicle_id = id;
  h.horizon_seq = horizon_seq;
  h.first_index = first_index;
  h.ds_m = 1.0;
  h.road_length_m = 2000.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double s = static_cast<double>(first_index + static_cast<std::int64_t>(i));
    HorizonSampleValue v;
    v.curvature_1pm = s < 100.0 ? 0.0 : 1.0 / 60.0;
    v.bank_rad = 0.01;
    v.mu_x_map = 0.7;
    v.mu_y_map = 0.6;
    h.samples.push_back(v);
  }
  return h;
}

using fields::same_bits;

// The whole message content, field by field, to the bit (the field table's comparison).
void expect_identical(const Assessment& a, const Assessment& b) {
  const char* differs = fields::first_difference(fields::kRiskAssessmentFields, a, b);
  EXPECT_EQ(differs, nullptr) << differs;
}

bool all_finite(const Assessment& a) {
  return fields::all_finite(fields::kRiskAssessmentFields, a);
}

bool preview_zero(const Assessment& a) {
  return !a.exceedance_ahead && a.exceed_distance_m == 0.0 && a.exceed_time_s == 0.0 &&
         a.peak_util == 0.0 && a.peak_distance_m == 0.0 && a.safe_speed_mps == 0.0 &&
         a.required_decel_mps2 == 0.0 && !a.hazard_ahead && a.hazard_start_s_m == 0.0 &&
         a.hazard_end_s_m == 0.0 && a.hazard_binding_s_m == 0.0 && a.hazard_safe_speed_mps == 0.0 &&
         a.envelope_low_mps == 0.0 && a.envelope_medium_mps == 0.0 &&
         a.envelope_strong_mps == 0.0 && a.hazard_required_decel_mps2 == 0.0;
}

TEST(RiskEstimatorCore, JoinsStateAndPositionInEitherOrder) {
  RiskEstimatorCore core(config());
  EXPECT_TRUE(core.on_horizon(horizon(1, 1, 0, 301)).empty());
  // State first.
  EXPECT_TRUE(core.on_state(state(1, 1)).empty());
  auto out = core.on_position(position(1, 1, 10.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].vehicle_id, 1u);
  EXPECT_EQ(out[0].seq, 1u);
  EXPECT_EQ(out[0].source_stamp.monotonic_ns, 1001);
  EXPECT_EQ(out[0].source_stamp.realtime_ns, 2001);
  EXPECT_EQ(out[0].source_stamp.sim_time_s, 0.01);
  EXPECT_EQ(out[0].status, Status::kOk);
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kOk);
  EXPECT_EQ(out[0].horizon_seq, 1u);
  // Position first.
  EXPECT_TRUE(core.on_position(position(1, 2, 10.5)).empty());
  out = core.on_state(state(1, 2));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].seq, 2u);
  // Out of step by several samples: each joins with its own partner.
  for (std::uint64_t k = 3; k <= 6; ++k) EXPECT_TRUE(core.on_state(state(1, k)).empty());
  for (std::uint64_t k = 3; k <= 6; ++k) {
    out = core.on_position(position(1, k, 10.0 + static_cast<double>(k)));
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].seq, k);
  }
  EXPECT_EQ(core.drops().total(), 0u);
  EXPECT_EQ(core.vehicle_count(), 1u);
}

TEST(RiskEstimatorCore, OutputEqualsTheRiskLibraryBitForBit) {
  CoreConfig c = config();
  RiskEstimatorCore core(c);
  const HorizonInput h = horizon(1, 1, 5, 301);
  core.on_horizon(h);
  for (std::uint64_t k = 1; k <= 40; ++k) {
    const StateSample st = state(1, k, 15.0 + 0.3 * static_cast<double>(k));
    const double s = 5.0 + 2.37 * static_cast<double>(k);
    const PositionSample p = position(1, k, s);
    core.on_state(st);
    const auto out = core.on_position(p);
    ASSERT_EQ(out.size(), 1u);
    // The library called directly, with the window built here from the grid: the preview
    // length, or at speed LOW's stopping distance u t_r + u^2 / (2 a).
    const double u = st.speed_mps;
    const double window_m =
        std::max(c.preview_length_m,
                 u * c.advice.low.reaction_time_s + u * u / (2.0 * c.advice.low.deceleration_mps2));
    std::vector<risk::HorizonPoint> window;
    for (std::size_t i = 0; i < h.samples.size(); ++i) {
      const double si = static_cast<double>(h.first_index + static_cast<std::int64_t>(i)) * 1.0;
      if (si < s || si > s + window_m) continue;
      const HorizonSampleValue& v = h.samples[i];
      window.push_back(
          {si, v.curvature_1pm, v.dcurvature_1pm2, v.bank_rad, v.mu_x_map, v.mu_y_map});
    }
    risk::OperatingPoint op;
    op.speed_mps = st.speed_mps;
    op.longitudinal_acceleration_mps2 = st.ax_mps2;
    op.curvature_1pm = p.curvature_1pm;
    op.dcurvature_ds_1pm2 = p.dcurvature_1pm2;
    op.chest_lean_rad = st.chest_lean_rad;
    op.chest_lean_rate_radps = st.chest_lean_rate_radps;
    op.bank_rad = p.bank_rad;
    op.mu_x_max = p.mu_x_map;
    op.mu_y_max = p.mu_y_map;
    op.measured_roll_rad = st.roll_rad;
    const risk::RiskAssessment r = risk::assess(*c.vehicle, op, s, window, c.options, c.advice);
    const Assessment& a = out[0];
    ASSERT_EQ(r.now.status, risk::RiskStatus::kOk);
    EXPECT_EQ(a.status, Status::kOk);
    EXPECT_TRUE(same_bits(a.mu_x_map, 0.9));
    EXPECT_TRUE(same_bits(a.mu_y_map, 0.8));
    EXPECT_TRUE(same_bits(a.phi_equ_rad, r.now.phi_equ_rad));
    EXPECT_TRUE(same_bits(a.phi_min_rad, r.now.phi_min_rad));
    EXPECT_TRUE(same_bits(a.phi_max_rad, r.now.phi_max_rad));
    EXPECT_TRUE(same_bits(a.util_equ_front, r.now.utilization_equ.front));
    EXPECT_TRUE(same_bits(a.util_equ_rear, r.now.utilization_equ.rear));
    EXPECT_TRUE(same_bits(a.util_now_front, r.now.utilization_measured.front));
    EXPECT_TRUE(same_bits(a.util_now_rear, r.now.utilization_measured.rear));
    EXPECT_TRUE(same_bits(a.margin_rad, r.now.roll_margin_rad));
    EXPECT_EQ(a.exceedance_ahead, r.ahead.exceedance_found);
    EXPECT_TRUE(same_bits(a.exceed_distance_m, r.ahead.exceedance_distance_m));
    EXPECT_TRUE(same_bits(a.exceed_time_s, r.ahead.exceedance_time_s));
    EXPECT_TRUE(same_bits(a.peak_util, r.ahead.peak_utilization));
    EXPECT_TRUE(same_bits(a.peak_distance_m, r.ahead.peak_distance_m));
    EXPECT_TRUE(same_bits(a.safe_speed_mps, r.ahead.safe_speed_mps));
    EXPECT_TRUE(same_bits(a.required_decel_mps2, r.ahead.required_deceleration_mps2));
    EXPECT_EQ(a.hazard_ahead, r.advice.hazard_ahead);
    EXPECT_TRUE(same_bits(a.hazard_start_s_m, r.advice.hazard.start_s_m));
    EXPECT_TRUE(same_bits(a.hazard_end_s_m, r.advice.hazard.end_s_m));
    EXPECT_TRUE(same_bits(a.hazard_binding_s_m, r.advice.hazard.binding_s_m));
    EXPECT_TRUE(same_bits(a.hazard_safe_speed_mps, r.advice.hazard.recommended_speed_mps));
    EXPECT_TRUE(same_bits(a.envelope_low_mps, r.advice.envelope_low_mps));
    EXPECT_TRUE(same_bits(a.envelope_medium_mps, r.advice.envelope_medium_mps));
    EXPECT_TRUE(same_bits(a.envelope_strong_mps, r.advice.envelope_strong_mps));
    EXPECT_TRUE(same_bits(a.s_m, s));
    EXPECT_TRUE(same_bits(a.speed_mps, st.speed_mps));
    EXPECT_TRUE(same_bits(a.ax_mps2, st.ax_mps2));
    if (k == 40) {
      EXPECT_TRUE(a.hazard_ahead);
      EXPECT_LT(a.hazard_safe_speed_mps, st.speed_mps);
      // The test reaches the circle: a real exceedance ahead, so the comparison means something.
      EXPECT_TRUE(a.exceedance_ahead);
      EXPECT_GT(a.peak_util, 1.0);
      EXPECT_GT(a.required_decel_mps2, 0.0);
    }
  }
}

TEST(RiskEstimatorCore, BatchAndDistributedOrdersGiveTheSameBits) {
  // One order as the batch runner calls it (horizon, state, position), one with the topics
  // arriving shuffled and the horizon last: identical assessments.
  RiskEstimatorCore batch(config());
  RiskEstimatorCore shuffled(config());
  std::vector<Assessment> a, b;
  const auto append = [](std::vector<Assessment>& to, std::vector<Assessment> more) {
    to.insert(to.end(), more.begin(), more.end());
  };
  for (std::uint64_t k = 1; k <= 30; ++k) {
    const std::uint64_t hseq = k < 15 ? 1 : 2;  // a new horizon from state 15 on
    const std::int64_t first = hseq == 1 ? 0 : 40;
    const double s = 3.0 * static_cast<double>(k);
    if (k == 1 || k == 15) append(a, batch.on_horizon(horizon(1, hseq, first, 301)));
    append(a, batch.on_state(state(1, k)));
    append(a, batch.on_position(position(1, k, s, hseq)));
    append(b, shuffled.on_position(position(1, k, s, hseq)));
    if (k == 1 || k == 15) append(b, shuffled.on_horizon(horizon(1, hseq, first, 301)));
    append(b, shuffled.on_state(state(1, k)));
  }
  ASSERT_EQ(a.size(), 30u);
  ASSERT_EQ(b.size(), 30u);
  for (std::size_t i = 0; i < a.size(); ++i) expect_identical(a[i], b[i]);
}

TEST(RiskEstimatorCore, WaitsForTheHorizonThePositionNames) {
  RiskEstimatorCore core(config());
  core.on_horizon(horizon(1, 1, 0, 301));
  core.on_state(state(1, 1));
  // Position 1 names horizon 2, which is still on its way: nothing yet.
  EXPECT_TRUE(core.on_position(position(1, 1, 160.0, 2)).empty());
  const auto out = core.on_horizon(horizon(1, 2, 150, 301));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].horizon_seq, 2u);
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kOk);
  // A late position naming an older horizon still kept gets that one.
  core.on_state(state(1, 2));
  const auto late = core.on_position(position(1, 2, 100.0, 1));
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0].horizon_seq, 1u);
}

TEST(RiskEstimatorCore, MarksMissingStaleAndShortHorizons) {
  RiskEstimatorCore core(config());
  // Missing: the map had no horizon (horizon_seq 0), or the vehicle is off the map.
  core.on_state(state(1, 1));
  auto out = core.on_position(position(1, 1, 10.0, 0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kMissing);
  EXPECT_EQ(out[0].status, Status::kOk);  // the instant is still assessed
  EXPECT_GT(out[0].phi_max_rad, 0.0);
  EXPECT_TRUE(preview_zero(out[0]));

  PositionSample off = position(1, 2, 0.0, 0);
  off.status = MatchStatus::kOffMap;
  off.curvature_1pm = off.dcurvature_1pm2 = off.bank_rad = off.mu_x_map = off.mu_y_map = 0.0;
  core.on_state(state(1, 2));
  out = core.on_position(off);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, Status::kInvalidInput);  // no mapped adhesion: nothing to assess
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kMissing);
  EXPECT_TRUE(preview_zero(out[0]));
  EXPECT_EQ(out[0].phi_max_rad, 0.0);
  EXPECT_EQ(out[0].mu_x_map, 0.0);

  // Stale: the newest horizon is behind the vehicle, or starts ahead of it.
  core.on_horizon(horizon(1, 1, 0, 101));
  core.on_state(state(1, 3));
  out = core.on_position(position(1, 3, 120.0, 1));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kStale);
  EXPECT_EQ(out[0].status, Status::kOk);
  EXPECT_TRUE(preview_zero(out[0]));
  core.on_horizon(horizon(1, 2, 200, 301));
  core.on_state(state(1, 4));
  out = core.on_position(position(1, 4, 150.0, 2));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kStale);
  EXPECT_TRUE(preview_zero(out[0]));

  // Short: covers the vehicle, ends before s + preview (the road's end): previewed as far as
  // it goes.
  core.on_horizon(horizon(1, 3, 200, 60));
  core.on_state(state(1, 5));
  out = core.on_position(position(1, 5, 210.0, 3));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kShort);
  EXPECT_GT(out[0].peak_util, 0.0);
  EXPECT_LE(out[0].peak_distance_m, 49.0);
  // Exactly covering: OK.
  core.on_horizon(horizon(1, 4, 200, 161));
  core.on_state(state(1, 6));
  out = core.on_position(position(1, 6, 210.0, 4));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kOk);
  for (const auto& a : out) EXPECT_TRUE(all_finite(a));
}

// At speed the window reaches LOW's stopping distance, u t_r + u^2 / (2 a) (written out here),
// beyond the configured preview_length_m: a tight circle 390 m ahead is a hazard at 45 m/s,
// and beyond the window at 20 m/s (where the stopping distance is shorter than 150 m).
TEST(RiskEstimatorCore, AtSpeedTheWindowReachesTheLowStoppingDistance) {
  const CoreConfig c = config();
  const risk::EnvelopeLevel& low = c.advice.low;
  const auto stop_m = [&](double u) {
    return u * low.reaction_time_s + u * u / (2.0 * low.deceleration_mps2);
  };
  ASSERT_GT(stop_m(45.0), 400.0);
  ASSERT_LT(stop_m(20.0), c.preview_length_m);
  for (double speed : {45.0, 20.0}) {
    RiskEstimatorCore core(c);
    HorizonInput h = horizon(1, 1, 0, 1000);
    for (std::size_t i = 0; i < h.samples.size(); ++i)
      h.samples[i].curvature_1pm = i < 400 ? 0.0 : 1.0 / 60.0;
    core.on_horizon(h);
    core.on_state(state(1, 1, speed));
    PositionSample p = position(1, 1, 10.0, 1);
    p.curvature_1pm = p.dcurvature_1pm2 = 0.0;
    const auto out = core.on_position(p);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].horizon_status, HorizonStatus::kOk);
    if (speed > 40.0) {
      EXPECT_TRUE(out[0].hazard_ahead);
      EXPECT_EQ(out[0].hazard_start_s_m, 400.0);
    } else {
      EXPECT_FALSE(out[0].hazard_ahead);
    }
  }
}

TEST(RiskEstimatorCore, StatusMappingAndCaps) {
  RiskEstimatorCore core(config());
  // On a straight no speed reaches the target: the library's +inf is reported as the cap.
  HorizonInput straight = horizon(1, 1, 0, 301);
  for (auto& v : straight.samples) v.curvature_1pm = 0.0;
  core.on_horizon(straight);
  StateSample st = state(1, 1);
  PositionSample p = position(1, 1, 10.0);
  p.curvature_1pm = 0.0;
  core.on_state(st);
  auto out = core.on_position(p);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].safe_speed_mps, kUnboundedSafeSpeed_mps);
  EXPECT_EQ(out[0].required_decel_mps2, 0.0);
  // The advice has no such cap: no hazard, and every hazard field and envelope 0.
  EXPECT_FALSE(out[0].hazard_ahead);
  EXPECT_EQ(out[0].hazard_safe_speed_mps, 0.0);
  EXPECT_EQ(out[0].hazard_end_s_m, 0.0);
  EXPECT_EQ(out[0].envelope_low_mps, 0.0);
  EXPECT_EQ(out[0].envelope_medium_mps, 0.0);
  EXPECT_EQ(out[0].envelope_strong_mps, 0.0);
  EXPECT_EQ(out[0].hazard_required_decel_mps2, 0.0);
  EXPECT_EQ(out[0].s_m, 10.0);
  EXPECT_EQ(out[0].speed_mps, st.speed_mps);
  // A longitudinal demand beyond the ellipse: no admissible lean.
  st = state(1, 2);
  st.ax_mps2 = -9.0;  // about 0.92 g at mu_x 0.9
  p = position(1, 2, 11.0);
  core.on_state(st);
  out = core.on_position(p);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, Status::kNoAdmissibleLean);
  EXPECT_TRUE(all_finite(out[0]));
  // Plausible but outside the model's domain (reversing): assessed as invalid input, zeros.
  st = state(1, 3, -1.0);
  core.on_state(st);
  out = core.on_position(position(1, 3, 12.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, Status::kInvalidInput);
  EXPECT_EQ(out[0].phi_equ_rad, 0.0);
  EXPECT_EQ(out[0].safe_speed_mps, 0.0);
  EXPECT_EQ(core.drops().total(), 0u);
}

TEST(RiskEstimatorCore, InvalidSamplesAreDroppedAndCounted) {
  RiskEstimatorCore core(config());
  core.on_horizon(horizon(1, 1, 0, 301));
  std::uint64_t expected = 0;
  const auto bad_state = [&](auto mutate) {
    StateSample s = state(1, 100);
    mutate(s);
    EXPECT_TRUE(core.on_state(s).empty());
    EXPECT_EQ(core.drops().invalid_state, ++expected);
  };
  bad_state([](StateSample& s) { s.speed_mps = kNaN; });
  bad_state([](StateSample& s) { s.roll_rad = -kInf; });
  bad_state([](StateSample& s) { s.speed_mps = 200.0; });
  bad_state([](StateSample& s) { s.chest_lean_rate_radps = 1e9; });
  bad_state([](StateSample& s) { s.ax_mps2 = kInf; });
  bad_state([](StateSample& s) { s.source_stamp.sim_time_s = kNaN; });
  EXPECT_EQ(core.drops().total(), expected);

  expected = 0;
  const auto bad_position = [&](auto mutate) {
    PositionSample p = position(1, 100, 10.0);
    mutate(p);
    EXPECT_TRUE(core.on_position(p).empty());
    EXPECT_EQ(core.drops().invalid_position, ++expected);
  };
  bad_position([](PositionSample& p) { p.s_m = kNaN; });
  bad_position([](PositionSample& p) { p.mu_y_map = -0.1; });
  bad_position([](PositionSample& p) { p.mu_x_map = kInf; });
  bad_position([](PositionSample& p) { p.curvature_1pm = 1e6; });
  bad_position([](PositionSample& p) { p.bank_rad = kNaN; });

  expected = 0;
  const auto bad_horizon = [&](auto mutate) {
    HorizonInput h = horizon(1, 5, 0, 301);
    mutate(h);
    EXPECT_TRUE(core.on_horizon(h).empty());
    EXPECT_EQ(core.drops().invalid_horizon, ++expected);
  };
  bad_horizon([](HorizonInput& h) { h.samples[17].mu_y_map = kNaN; });
  bad_horizon([](HorizonInput& h) { h.samples[0].curvature_1pm = kInf; });
  bad_horizon([](HorizonInput& h) { h.ds_m = 0.0; });
  bad_horizon([](HorizonInput& h) { h.ds_m = kNaN; });
  bad_horizon([](HorizonInput& h) { h.samples.resize(2000); });
  bad_horizon(
      [](HorizonInput& h) { h.first_index = std::numeric_limits<std::int64_t>::max() / 2; });
  bad_horizon([](HorizonInput& h) { h.horizon_seq = 0; });
  EXPECT_EQ(core.drops().total(), 6u + 5u + 7u);
  // The valid horizon 1 is still in use: the next valid pair is assessed with it.
  core.on_state(state(1, 1));
  const auto out = core.on_position(position(1, 1, 10.0));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kOk);
}

TEST(RiskEstimatorCore, StaleAndOverflowingUnmatchedEntriesAreDroppedAndCounted) {
  CoreConfig c = config();
  c.join_buffer_size = 3;
  RiskEstimatorCore core(c);
  // State 1 never gets its position (road_map dropped it): once 2 joins, 1 is stale.
  core.on_state(state(1, 1));
  core.on_state(state(1, 2));
  EXPECT_EQ(core.on_position(position(1, 2, 10.0, 0)).size(), 1u);
  EXPECT_EQ(core.drops().unmatched_stale, 1u);
  // A partner arriving for an already stale seq is dropped too, and so is a repeat.
  EXPECT_TRUE(core.on_position(position(1, 1, 9.0, 0)).empty());
  EXPECT_EQ(core.drops().unmatched_stale, 2u);
  EXPECT_TRUE(core.on_state(state(1, 2)).empty());
  EXPECT_EQ(core.drops().duplicate, 1u);
  // More unmatched than the buffer holds: the oldest go.
  for (std::uint64_t k = 3; k <= 7; ++k) core.on_state(state(1, k));
  EXPECT_EQ(core.drops().unmatched_overflow, 2u);
  // Position 3 lost its state to the overflow: it waits unmatched until 5 joins, then is stale.
  EXPECT_TRUE(core.on_position(position(1, 3, 11.0, 0)).empty());
  EXPECT_EQ(core.on_position(position(1, 5, 12.0, 0)).size(), 1u);
  EXPECT_EQ(core.drops().unmatched_stale, 3u);
  EXPECT_EQ(core.drops().total(), 6u);  // 3 stale + 1 duplicate + 2 overflow
}

TEST(RiskEstimatorCore, AWaitThatCannotEndIsForcedNotEndless) {
  CoreConfig c = config();
  c.join_buffer_size = 2;
  RiskEstimatorCore core(c);
  core.on_horizon(horizon(1, 1, 0, 301));
  // Positions name horizon 2, which comes invalid: released at once with the newest valid one.
  core.on_state(state(1, 1));
  EXPECT_TRUE(core.on_position(position(1, 1, 10.0, 2)).empty());
  HorizonInput broken = horizon(1, 2, 0, 301);
  broken.samples[3].mu_x_map = kNaN;
  auto out = core.on_horizon(broken);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].horizon_seq, 1u);
  EXPECT_EQ(core.events().horizon_wait_forced, 1u);
  // Horizon 3 never comes: the queue is bounded, the oldest is released with what there is.
  std::size_t released = 0;
  for (std::uint64_t k = 2; k <= 6; ++k) {
    core.on_state(state(1, k));
    released += core.on_position(position(1, k, 10.0 + static_cast<double>(k), 3)).size();
  }
  EXPECT_EQ(released, 3u);  // 5 joined, 2 still waiting
  EXPECT_EQ(core.on_horizon(horizon(1, 3, 0, 301)).size(), 2u);
}

constexpr std::uint64_t kPlant = 0x5eed;
constexpr std::uint64_t kRestartedPlant = 0x7e57a27;
constexpr std::uint64_t kForgedSeq = 1'000'000'000;

StateSample state_of(std::uint64_t incarnation, std::uint32_t id, std::uint64_t seq) {
  StateSample s = state(id, seq);
  s.incarnation = incarnation;
  return s;
}
PositionSample position_of(std::uint64_t incarnation, std::uint32_t id, std::uint64_t seq) {
  PositionSample p = position(id, seq, 10.0 + 0.1 * static_cast<double>(seq % 1000));
  p.incarnation = incarnation;
  return p;
}
// One state and its position; the assessments that came out.
std::vector<Assessment> pair(RiskEstimatorCore& core, std::uint64_t incarnation, std::uint32_t id,
                             std::uint64_t seq, std::int64_t now_ns = 0) {
  std::vector<Assessment> out = core.on_state(state_of(incarnation, id, seq), now_ns);
  for (Assessment& a : core.on_position(position_of(incarnation, id, seq), now_ns))
    out.push_back(a);
  return out;
}

TEST(RiskEstimatorCore, AForgedHighSeqFromTheSameWriterIsRejectedAndGoodOnesKeepFlowing) {
  RiskEstimatorCore core(config());
  core.on_horizon(horizon(1, 1, 0, 301));
  for (std::uint64_t k = 1; k <= 20; ++k) ASSERT_EQ(pair(core, kPlant, 1, k).size(), 1u);
  // road_map refuses it too, but a forger can write a position as well.
  EXPECT_TRUE(pair(core, kPlant, 1, kForgedSeq).empty());
  EXPECT_EQ(core.drops().implausible_seq, 2u);
  for (std::uint64_t k = 21; k <= 40; ++k) {
    const auto out = pair(core, kPlant, 1, k);
    ASSERT_EQ(out.size(), 1u) << k;
    EXPECT_EQ(out[0].seq, k);
    EXPECT_EQ(out[0].incarnation, kPlant);
  }
  EXPECT_EQ(core.drops().total(), 2u);
}

TEST(RiskEstimatorCore, AfterAForgedHighSeqANewWriterIsAssessedAtOnce) {
  RiskEstimatorCore core(config());
  core.on_horizon(horizon(1, 1, 0, 301));
  for (std::uint64_t k = 1; k <= 5000; ++k) ASSERT_EQ(pair(core, kPlant, 1, k).size(), 1u);
  EXPECT_TRUE(pair(core, kPlant, 1, kForgedSeq).empty());
  // The plant restarted: seq 1 again, and the very first pair is assessed.
  core.on_state(state_of(kPlant, 1, 5001));  // the old plant's last state, partner lost
  const auto first = pair(core, kRestartedPlant, 1, 1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].seq, 1u);
  EXPECT_EQ(first[0].incarnation, kRestartedPlant);
  for (std::uint64_t k = 2; k <= 50; ++k) ASSERT_EQ(pair(core, kRestartedPlant, 1, k).size(), 1u);
  EXPECT_EQ(core.events().join_restarts, 2u);  // the first plant's first pair, and the restart
}

TEST(RiskEstimatorCore, AForgedAnchorCostsOneGoodPairAtMost) {
  // The first samples this estimator ever sees of vehicle 1 are forged, with the real
  // incarnation: the real pairs are assessed from the second on.
  RiskEstimatorCore core(config());
  core.on_horizon(horizon(1, 1, 0, 301));
  EXPECT_EQ(pair(core, kPlant, 1, kForgedSeq).size(), 1u);  // indistinguishable from a real one
  std::size_t assessed = 0;
  for (std::uint64_t k = 700; k < 720; ++k) {
    const auto out = pair(core, kPlant, 1, k);
    if (k > 700) {
      ASSERT_EQ(out.size(), 1u) << k;
    }
    assessed += out.size();
  }
  EXPECT_GE(assessed, 19u);
  // A forger of another incarnation is a writer too: the real one is assessed at its next pair.
  EXPECT_EQ(pair(core, 0, 1, kForgedSeq).size(), 1u);
  const auto back = pair(core, kPlant, 1, 720);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].seq, 720u);
}

TEST(RiskEstimatorCore, AFloodOfVehicleIdsNeverRefusesARealVehicle) {
  RiskEstimatorCore core(config());  // the default table: 1024 vehicles
  for (std::uint32_t v = 1; v <= 1100; ++v) core.on_state(state_of(0x0bad, 100000 + v, 1));
  EXPECT_EQ(core.vehicle_count(), 1024u);
  core.on_horizon(horizon(7, 1, 0, 301));
  const auto out = pair(core, kPlant, 7, 1);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].vehicle_id, 7u);
  EXPECT_EQ(out[0].horizon_status, HorizonStatus::kOk);  // its horizon was kept
  EXPECT_EQ(core.vehicle_count(), 1024u);
  EXPECT_EQ(core.evictions(), 1101u - 1024u);
  EXPECT_EQ(pair(core, kPlant, 7, 2).size(), 1u);
}

TEST(RiskEstimatorCore, IdleVehiclesExpire) {
  CoreConfig c = config();
  c.vehicles.idle_expiry_s = 1.0;
  RiskEstimatorCore core(c);
  constexpr std::int64_t kS = 1'000'000'000;
  core.on_state(state_of(kPlant, 1, 1), 0);
  core.on_state(state_of(kPlant, 2, 1), kS / 2);
  EXPECT_EQ(core.expire_idle(kS + kS / 4), 1u);
  EXPECT_EQ(core.vehicle_count(), 1u);
  EXPECT_EQ(core.expirations(), 1u);
  // Vehicle 1's unmatched state went with it: its position waits for a partner again.
  EXPECT_TRUE(core.on_position(position_of(kPlant, 1, 1), 2 * kS).empty());
}

TEST(RiskEstimatorCore, VehiclesAreIndependent) {
  CoreConfig c = config();
  c.vehicle_overrides[2] = vehicle("scooter");
  RiskEstimatorCore both(c);
  RiskEstimatorCore only1(c);
  RiskEstimatorCore only2(c);
  std::vector<Assessment> a1, a2, b1, b2;
  both.on_horizon(horizon(1, 1, 0, 301));
  both.on_horizon(horizon(2, 1, 50, 301));
  only1.on_horizon(horizon(1, 1, 0, 301));
  only2.on_horizon(horizon(2, 1, 50, 301));
  for (std::uint64_t k = 1; k <= 20; ++k) {
    const double kd = static_cast<double>(k);
    // Vehicle 2's state runs ahead of its position by two samples; vehicle 1 in step.
    for (auto& x : both.on_state(state(1, k, 18.0))) a1.push_back(x);
    for (auto& x : both.on_state(state(2, k + 2, 12.0))) a2.push_back(x);
    for (auto& x : both.on_position(position(1, k, 2.0 * kd))) a1.push_back(x);
    for (auto& x : both.on_position(position(2, k, 50.0 + kd))) a2.push_back(x);
    for (auto& x : only1.on_state(state(1, k, 18.0))) b1.push_back(x);
    for (auto& x : only1.on_position(position(1, k, 2.0 * kd))) b1.push_back(x);
    for (auto& x : only2.on_state(state(2, k + 2, 12.0))) b2.push_back(x);
    for (auto& x : only2.on_position(position(2, k, 50.0 + kd))) b2.push_back(x);
  }
  ASSERT_EQ(a1.size(), 20u);
  ASSERT_EQ(a1.size(), b1.size());
  ASSERT_EQ(a2.size(), b2.size());
  ASSERT_EQ(a2.size(), 18u);  // seq 3..20 joined; 21, 22 wait for their positions
  for (std::size_t i = 0; i < a1.size(); ++i) expect_identical(a1[i], b1[i]);
  for (std::size_t i = 0; i < a2.size(); ++i) expect_identical(a2[i], b2[i]);
  EXPECT_EQ(both.vehicle_count(), 2u);
  // Different vehicles, different answers for one operating point.
  EXPECT_NE(both.vehicle_for(1).parameters().name, both.vehicle_for(2).parameters().name);
  EXPECT_EQ(both.drops().unmatched_stale, 2u);  // vehicle 2's positions 1 and 2
}

TEST(RiskEstimatorCore, NeverANonFiniteNumberOut) {
  // Garbage, extremes and ordinary values mixed on all three inputs: whatever comes out is
  // finite, and every input is either assessed, waiting, or counted as dropped.
  CoreConfig c = config();
  c.options.split = risk::LongitudinalSplit::kBrakeDistribution;
  RiskEstimatorCore core(c);
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double specials[] = {kNaN,   kInf,   -kInf,
                             0.0,    -0.0,   1e308,
                             -1e308, 1e-310, std::numeric_limits<double>::denorm_min()};
  const auto value = [&](double lo, double hi) {
    const double r = unit(rng);
    if (r < 0.05) return specials[rng() % std::size(specials)];
    if (r < 0.10) return (unit(rng) - 0.5) * 1e4;
    return lo + (hi - lo) * unit(rng);
  };
  std::size_t outputs = 0, ok = 0;
  for (std::uint64_t k = 1; k <= 4000; ++k) {
    const auto id = static_cast<std::uint32_t>(rng() % 3);
    std::vector<Assessment> out;
    if (k % 40 == 1) {
      HorizonInput h = horizon(id, k, static_cast<std::int64_t>(rng() % 400), 301);
      for (auto& v : h.samples) {
        if (unit(rng) < 0.002) v.mu_y_map = value(0.0, 1.2);
        v.curvature_1pm = value(-0.05, 0.05);
        v.bank_rad = value(-0.2, 0.2);
      }
      out = core.on_horizon(h);
    }
    StateSample s = state(id, k, value(0.0, 60.0));
    s.ax_mps2 = value(-10.0, 5.0);
    s.roll_rad = value(-1.0, 1.0);
    s.chest_lean_rad = value(-0.4, 0.4);
    s.chest_lean_rate_radps = value(-2.0, 2.0);
    s.yaw_rate_radps = value(-1.0, 1.0);
    PositionSample p = position(id, k, value(0.0, 700.0), k - (k - 1) % 40);
    p.curvature_1pm = value(-0.1, 0.1);
    p.dcurvature_1pm2 = value(-0.01, 0.01);
    p.bank_rad = value(-0.3, 0.3);
    p.mu_x_map = value(0.0, 1.5);
    p.mu_y_map = value(0.0, 1.5);
    if (unit(rng) < 0.5) {
      for (auto& a : core.on_state(s)) out.push_back(a);
      for (auto& a : core.on_position(p)) out.push_back(a);
    } else {
      for (auto& a : core.on_position(p)) out.push_back(a);
      for (auto& a : core.on_state(s)) out.push_back(a);
    }
    for (const Assessment& a : out) {
      ++outputs;
      ASSERT_TRUE(all_finite(a)) << "seq " << a.seq;
      if (a.status != Status::kInvalidInput) ++ok;
    }
  }
  EXPECT_GT(outputs, 1000u);
  EXPECT_GT(ok, 500u);
  EXPECT_GT(core.drops().total(), 100u);
}

}  // namespace
}  // namespace leanguard::risk_estimator

namespace leanguard::risk_estimator {
namespace {

TEST(RiskEstimatorRoadInputs, WindowIsTheRoadHorizonToTheBit) {
  // The core recomputes s from the grid index: it must equal the road library's own s_m.
  const road::Road road = road::load_road_file(kSource + "/config/roads/mountain_pass.yaml");
  const road::Horizon h = road::build_horizon(road, 733.4);
  const HorizonInput in = to_horizon_input(3, 7, h, road.length_m());
  const PreviewWindow w = preview_window(&in, 733.4, 150.0);
  ASSERT_EQ(w.status, HorizonStatus::kOk);
  ASSERT_EQ(w.points.size(), 150u);
  std::size_t matched = 0;
  for (const risk::HorizonPoint& p : w.points) {
    for (const road::HorizonSample& s : h.samples) {
      if (!same_bits(s.s_m, p.s_m)) continue;
      const risk::HorizonPoint q = risk::to_horizon_point(s);
      EXPECT_TRUE(same_bits(q.curvature_1pm, p.curvature_1pm) &&
                  same_bits(q.dcurvature_ds_1pm2, p.dcurvature_ds_1pm2) &&
                  same_bits(q.bank_rad, p.bank_rad) && same_bits(q.mu_x, p.mu_x) &&
                  same_bits(q.mu_y, p.mu_y));
      ++matched;
    }
  }
  EXPECT_EQ(matched, w.points.size());
}

}  // namespace
}  // namespace leanguard::risk_estimator
