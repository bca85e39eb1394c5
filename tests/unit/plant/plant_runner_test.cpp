// The plant node's timing loops (harness/plant/plant_runner.hpp) driven through a fake bus and
// a fake CLOCK_MONOTONIC: lockstep publishes every sample of every vehicle once, in order, and
// steps only once each state is answered; it ignores warnings that answer no pending state, ends
// on a timeout naming the state still awaited, and sees a stop within one poll slice. Realtime
// publishes sample k at start + (k + 1) periods whatever the lateness before, records each
// wake-up's lateness and counts a period whose work began after the next deadline; after a
// stall of more periods than it catches up, it steps through the stale samples unpublished and
// publishes the newest due one.
#include "harness/plant/plant_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace leanguard::plant {
namespace {

constexpr std::int64_t kMs = 1'000'000;
const std::string kScenario =
    std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/scenarios/default.yaml";

scenario::Scenario short_ride(double duration_s, double rate_hz) {
  scenario::Scenario sc = scenario::load_scenario(kScenario);
  sc.duration_s = duration_s;
  sc.output_rate_hz = rate_hz;
  return sc;
}

struct Published {
  std::uint32_t vehicle_id = 0;
  std::uint64_t seq = 0;
  std::int64_t at_ns = 0;
  bool speed_capped = false;  // the rider holds a warning's recommended speed
  double s_m = 0.0;
  double speed_mps = 0.0;
};

// The bus and the clock. Every published state is answered (a NONE warning of the same vehicle
// and seq), unless `silent` names the vehicle, after `answer_after_waits` waits for inputs;
// `extra` warnings go out with each answer.
class FakeIo final : public PlantIo {
 public:
  std::int64_t now = 1'000 * kMs;
  std::map<std::int64_t, std::int64_t> late_ns;  // sleep deadline -> lateness of the wake-up
  std::optional<std::uint32_t> silent;
  int answer_after_waits = 1;
  std::optional<std::int64_t> stop_at_ns;
  // What to send with the answer to (vehicle, seq); empty: the NONE answer alone.
  std::function<std::vector<WarningSample>(std::uint32_t, std::uint64_t)> answers;

  std::vector<Published> published;
  std::vector<std::int64_t> sleeps_ns;  // each sleep's length
  std::vector<std::int64_t> waits_ns;
  std::vector<std::string> drops;

  std::uint64_t publish(std::uint32_t vehicle_id, const scenario::ScenarioStepper& s) override {
    const auto seq = static_cast<std::uint64_t>(s.index() + 1);
    published.push_back(
        {vehicle_id, seq, now, s.rider().speed_cap().active, s.row().s_m, s.row().speed_mps});
    if (silent != vehicle_id) pending_.push_back({vehicle_id, seq});
    return seq;
  }
  void take(const std::function<void(const WarningSample&)>& on_warning,
            const std::function<void(const CommandSample&)>&) override {
    if (waits_ < answer_after_waits) return;
    for (const auto& [vehicle, seq] : pending_) {
      if (answers) {
        for (const WarningSample& w : answers(vehicle, seq)) on_warning(w);
      } else {
        on_warning(none(vehicle, seq));
      }
    }
    pending_.clear();
    waits_ = 0;
  }
  // A wait ends when an input may have come, here each millisecond, or at its timeout.
  void wait_for_inputs(std::chrono::nanoseconds timeout) override {
    waits_ns.push_back(timeout.count());
    now += std::min<std::int64_t>(timeout.count(), kMs);
    ++waits_;
  }
  std::int64_t now_ns() override { return now; }
  // A stop request ends a sleep, as the node's does.
  void sleep_until_ns(std::int64_t deadline_ns) override {
    sleeps_ns.push_back(deadline_ns - now);
    if (stop_at_ns && *stop_at_ns > now && *stop_at_ns <= deadline_ns) {
      now = *stop_at_ns;
      return;
    }
    const auto late = late_ns.find(deadline_ns);
    now = std::max(now, deadline_ns) + (late == late_ns.end() ? 0 : late->second);
  }
  bool stop_requested() override { return stop_at_ns && now >= *stop_at_ns; }
  void dropped(const char* topic, std::uint32_t vehicle_id, const std::string& why) override {
    drops.push_back(std::string(topic) + " " + std::to_string(vehicle_id) + ": " + why);
  }

  static WarningSample none(std::uint32_t vehicle, std::uint64_t seq) {
    WarningSample w;
    w.vehicle_id = vehicle;
    w.seq = seq;
    return w;
  }

 private:
  std::vector<std::pair<std::uint32_t, std::uint64_t>> pending_;
  int waits_ = 0;
};

// A fleet: each vehicle rides its own scenario to its own end, exactly as it rides alone.
TEST(PlantRunner, FleetVehiclesRideTheirOwnScenarios) {
  scenario::Scenario slow = short_ride(0.2, 100.0);
  scenario::Scenario fast = slow;
  fast.duration_s = 0.1;
  fast.initial_s_m = 40.0;
  fast.initial_speed_mps = slow.initial_speed_mps * 1.5;
  scenario::Fleet fleet = scenario::uniform_fleet(slow, {5});
  fleet.vehicles.push_back({9, fast});
  FakeIo io;
  health::HealthCounters counters;
  PlantRunner runner(fleet, io, counters);
  ASSERT_EQ(runner.run_lockstep(5.0), RunEnd::kFinished);
  EXPECT_EQ(counters.vehicles, 2u);
  for (const auto& [id, alone] : {std::pair{5u, slow}, std::pair{9u, fast}}) {
    scenario::ScenarioStepper stepper(alone);
    std::size_t k = 0;
    for (const Published& p : io.published) {
      if (p.vehicle_id != id) continue;
      ASSERT_EQ(p.seq, k + 1) << id;
      EXPECT_EQ(p.s_m, stepper.row().s_m) << id << " sample " << k;
      EXPECT_EQ(p.speed_mps, stepper.row().speed_mps) << id << " sample " << k;
      ++k;
      if (!stepper.done()) stepper.advance();
    }
    EXPECT_EQ(k, static_cast<std::size_t>(alone.duration_s * 100.0 + 0.5) + 1) << id;
  }
}

TEST(PlantRunner, LockstepPublishesEverySampleOnceAndStepsOnlyWhenAnswered) {
  const scenario::Scenario sc = short_ride(0.2, 100.0);
  FakeIo io;
  io.answer_after_waits = 2;  // the runner must wait for its answers
  health::HealthCounters counters;
  const scenario::Fleet fleet = scenario::uniform_fleet(sc, {1, 2});
  PlantRunner runner(fleet, io, counters);
  EXPECT_EQ(counters.vehicles.load(), 2u);
  ASSERT_EQ(runner.run_lockstep(5.0), RunEnd::kFinished);

  // floor(0.2 s * 100 Hz) + 1 samples per vehicle, seq k + 1, vehicles in order per sample.
  const std::size_t samples = 21;
  ASSERT_EQ(io.published.size(), 2 * samples);
  for (std::size_t k = 0; k < samples; ++k) {
    EXPECT_EQ(io.published[2 * k].vehicle_id, 1u);
    EXPECT_EQ(io.published[2 * k + 1].vehicle_id, 2u);
    EXPECT_EQ(io.published[2 * k].seq, k + 1);
    EXPECT_EQ(io.published[2 * k + 1].seq, k + 1);
  }
  // Two waits per sample, each for the time left to the lockstep timeout (not sliced: a stop
  // request ends the real wait).
  EXPECT_EQ(io.waits_ns.size(), 2 * samples);
  for (std::int64_t w : io.waits_ns) {
    EXPECT_LE(w, 5'000 * kMs);
    EXPECT_GT(w, 5'000 * kMs - 2 * kMs);
  }
  for (const auto& v : runner.vehicles()) {
    EXPECT_TRUE(v.finished);
    EXPECT_EQ(v.stepper->index(), static_cast<long>(samples - 1));
  }
  EXPECT_TRUE(io.drops.empty());
}

TEST(PlantRunner, LockstepTimeoutNamesTheStateStillAwaited) {
  const scenario::Scenario sc = short_ride(1.0, 100.0);
  FakeIo io;
  io.silent = 2;  // vehicle 2's warnings never come
  health::HealthCounters counters;
  const scenario::Fleet fleet = scenario::uniform_fleet(sc, {1, 2});
  PlantRunner runner(fleet, io, counters);
  const std::int64_t start_ns = io.now;
  ASSERT_EQ(runner.run_lockstep(0.3), RunEnd::kLockstepTimeout);
  EXPECT_EQ(runner.pending(), "vehicle 2 seq 1");
  EXPECT_EQ(io.published.size(), 2u);  // sample 0 only
  EXPECT_GE(io.now - start_ns, 300 * kMs);
  EXPECT_LT(io.now - start_ns, 300 * kMs + 50 * kMs);
}

TEST(PlantRunner, LockstepSeesAStopWhileWaiting) {
  const scenario::Scenario sc = short_ride(1.0, 100.0);
  FakeIo io;
  io.silent = 1;
  io.stop_at_ns = io.now + 120 * kMs;
  health::HealthCounters counters;
  const scenario::Fleet fleet = scenario::uniform_fleet(sc, {1});
  PlantRunner runner(fleet, io, counters);
  ASSERT_EQ(runner.run_lockstep(5.0), RunEnd::kStopped);
  EXPECT_LT(io.now - *io.stop_at_ns, 50 * kMs);
}

// The rider's reaction (docs/rider.md): advice at or above the rider's min_level is held as a
// speed cap from reaction_time_s after it was received.
TEST(PlantRunner, LockstepAppliesOnlyTheWarningThatAnswersThePendingState) {
  const scenario::Scenario sc = short_ride(2.0, 100.0);
  const double reaction_s = sc.rider.warning.reaction_time_s;
  ASSERT_LT(reaction_s, 1.5);
  const auto advice = [](std::uint32_t vehicle, std::uint64_t seq) {
    WarningSample w = FakeIo::none(vehicle, seq);
    w.level = fields::WarningLevel::kStrong;
    w.has_recommendation = true;
    w.recommended_speed_mps = 3.0;
    w.hazard_end_distance_m = 500.0;
    return w;
  };
  const auto capped_from = [](const FakeIo& io) -> std::optional<std::uint64_t> {
    for (const Published& p : io.published) {
      if (p.speed_capped) return p.seq;
    }
    return std::nullopt;
  };

  // Advice for a state already answered (seq - 1), and a corrupt warning, beside every answer:
  // neither answers the pending state, so lockstep never applies the advice.
  FakeIo stale;
  stale.answers = [&](std::uint32_t vehicle, std::uint64_t seq) {
    std::vector<WarningSample> out;
    if (seq > 1) out.push_back(advice(vehicle, seq - 1));
    WarningSample corrupt = FakeIo::none(vehicle, seq);
    corrupt.level = static_cast<fields::WarningLevel>(9);
    out.push_back(corrupt);
    out.push_back(FakeIo::none(vehicle, seq));
    return out;
  };
  health::HealthCounters counters;
  const scenario::Fleet fleet = scenario::uniform_fleet(sc, {1});
  PlantRunner ignoring(fleet, stale, counters);
  ASSERT_EQ(ignoring.run_lockstep(5.0), RunEnd::kFinished);
  EXPECT_FALSE(capped_from(stale).has_value());
  EXPECT_EQ(stale.drops.size(), stale.published.size());  // one corrupt warning per state
  ASSERT_FALSE(stale.drops.empty());
  EXPECT_EQ(stale.drops.front().rfind("RiderWarning 1: ", 0), 0u) << stale.drops.front();

  // The same advice as the answer to state seq 11 (t = 0.1 s): the cap holds from the first
  // sample at or after 0.1 s + reaction_time_s.
  FakeIo answering;
  answering.answers = [&](std::uint32_t vehicle, std::uint64_t seq) {
    return std::vector<WarningSample>{seq == 11 ? advice(vehicle, seq)
                                                : FakeIo::none(vehicle, seq)};
  };
  PlantRunner applying(fleet, answering, counters);
  ASSERT_EQ(applying.run_lockstep(5.0), RunEnd::kFinished);
  const auto first = capped_from(answering);
  ASSERT_TRUE(first.has_value());
  const double first_capped_s = 0.01 * static_cast<double>(*first - 1);
  EXPECT_GE(first_capped_s, 0.1 + reaction_s - 1e-9);
  EXPECT_LT(first_capped_s, 0.1 + reaction_s + 0.01 + 1e-9);
}

TEST(PlantRunner, RealtimePublishesOnAbsoluteDeadlinesAndCountsLateWakeUps) {
  const scenario::Scenario sc = short_ride(0.1, 100.0);  // 11 samples, 10 ms period
  FakeIo io;
  const std::int64_t start_ns = io.now;
  const std::int64_t period_ns = 10 * kMs;
  const auto deadline = [&](long k) { return start_ns + (k + 1) * period_ns; };
  io.late_ns[deadline(3)] = 2 * kMs;              // late, within its period
  io.late_ns[deadline(6)] = period_ns + 5 * kMs;  // began after deadline 7: an overrun
  health::HealthCounters counters;
  const scenario::Fleet fleet = scenario::uniform_fleet(sc, {1});
  PlantRunner runner(fleet, io, counters);
  ASSERT_EQ(runner.run_realtime(), RunEnd::kFinished);

  // Sample k goes out at deadline k plus its wake-up's lateness, or, when the loop is still busy
  // with period k - 1 (past deadline k, or before its mid-period step), as soon as it is free.
  ASSERT_EQ(io.published.size(), 11u);
  std::int64_t free_ns = 0;
  for (long k = 0; k < 11; ++k) {
    const auto late = io.late_ns.find(deadline(k));
    const std::int64_t woke =
        std::max(deadline(k), free_ns) + (late == io.late_ns.end() ? 0 : late->second);
    EXPECT_EQ(io.published[k].at_ns, woke) << "sample " << k;
    EXPECT_EQ(io.published[k].seq, static_cast<std::uint64_t>(k + 1));
    free_ns = std::max(woke, deadline(k) + period_ns / 2);
  }
  EXPECT_EQ(io.published[7].at_ns, deadline(6) + 15 * kMs);  // at once after the late period 6
  const auto jitter = counters.loop_jitter_us.summary();
  EXPECT_EQ(jitter.count, 11u);
  EXPECT_DOUBLE_EQ(jitter.max, 15'000.0);  // period 6's wake-up, 15 ms late
  EXPECT_EQ(counters.loop_overruns.load(), 1u);
}

TEST(PlantRunner, RealtimeStepsThroughAStallAndPublishesTheNewestDueSample) {
  const scenario::Scenario sc = short_ride(0.3, 100.0);  // 31 samples, 10 ms period
  FakeIo io;
  const std::int64_t start_ns = io.now;
  const std::int64_t period_ns = 10 * kMs;
  const auto deadline = [&](long k) { return start_ns + (k + 1) * period_ns; };
  io.late_ns[deadline(5)] = 123 * kMs;  // period 5 wakes 12.3 periods late: deadline 17 passed
  health::HealthCounters counters;
  const scenario::Fleet fleet = scenario::uniform_fleet(sc, {1});
  PlantRunner runner(fleet, io, counters);
  ASSERT_EQ(runner.run_realtime(), RunEnd::kFinished);
  ASSERT_GT(12, PlantRunner::kMaxCatchUpSamples);

  // Samples 0-4 on their deadlines; 5-16 stepped through; 17 at the late wake-up; 18-30 on their
  // deadlines again. The last sample (seq 31) goes out like any other.
  std::vector<std::pair<std::uint64_t, std::int64_t>> expected;  // (seq, at)
  for (long k = 0; k <= 4; ++k) expected.emplace_back(k + 1, deadline(k));
  expected.emplace_back(18, deadline(5) + 123 * kMs);
  for (long k = 18; k <= 30; ++k) expected.emplace_back(k + 1, deadline(k));
  ASSERT_EQ(io.published.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(io.published[i].seq, expected[i].first) << "publication " << i;
    EXPECT_EQ(io.published[i].at_ns, expected[i].second) << "publication " << i;
  }
  EXPECT_EQ(runner.unpublished_samples(), 12u);
  EXPECT_EQ(counters.loop_overruns.load(), 1u);
}

TEST(PlantRunner, RealtimeStallAtTheEndStillPublishesTheLastSample) {
  const scenario::Scenario sc = short_ride(0.1, 100.0);  // 11 samples
  FakeIo io;
  const std::int64_t start_ns = io.now;
  io.late_ns[start_ns + 4 * 10 * kMs] = 500 * kMs;  // period 3 wakes long after the ride's end
  health::HealthCounters counters;
  const scenario::Fleet fleet = scenario::uniform_fleet(sc, {1});
  PlantRunner runner(fleet, io, counters);
  ASSERT_EQ(runner.run_realtime(), RunEnd::kFinished);
  ASSERT_FALSE(io.published.empty());
  EXPECT_EQ(io.published.back().seq, 11u);
  EXPECT_EQ(io.published.size(), 4u);  // samples 0-2, then the last
  EXPECT_EQ(runner.unpublished_samples(), 7u);
}

TEST(PlantRunner, RealtimeSleepsWholePeriodsAndAStopEndsThem) {
  const scenario::Scenario sc = short_ride(10.0, 1.0);  // 1 s periods
  FakeIo io;
  io.stop_at_ns = io.now + 1'520 * kMs;
  health::HealthCounters counters;
  const scenario::Fleet fleet = scenario::uniform_fleet(sc, {1});
  PlantRunner runner(fleet, io, counters);
  ASSERT_EQ(runner.run_realtime(), RunEnd::kStopped);
  EXPECT_EQ(io.published.size(), 1u);  // sample 0 at 1 s; sample 1 would be at 2 s
  EXPECT_EQ(io.now, *io.stop_at_ns);   // the stop ended the sleep it came in
  // One sleep to each instant of the schedule: to sample 0's deadline (1 s), half a period to
  // its successor's computation, then toward sample 1's deadline until the stop.
  ASSERT_EQ(io.sleeps_ns.size(), 3u);
  EXPECT_EQ(io.sleeps_ns[0], 1'000 * kMs);
  EXPECT_EQ(io.sleeps_ns[1], 500 * kMs);
}

}  // namespace
}  // namespace leanguard::plant
