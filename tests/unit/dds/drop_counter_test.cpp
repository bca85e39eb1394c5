// The nodes' drop account (components/common/dds/drop_counter.hpp) on an injected clock: every
// drop counts in samples_dropped; the first ten are logged one line each, then at most one line
// per interval, which names the drops no line named; the node is DEGRADED from a drop until the
// hold passes without one, and a counter without a latch never changes the state.
#include "components/common/dds/drop_counter.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

namespace leanguard::dds {
namespace {

using namespace std::chrono_literals;

struct Rig {
  std::chrono::steady_clock::time_point now = std::chrono::steady_clock::time_point{} + 1000s;
  std::vector<std::string> lines;
  health::HealthCounters counters;

  DropCounter::Options options(std::string degraded_detail = "dropping bad samples") {
    DropCounter::Options o;
    o.degraded_detail = std::move(degraded_detail);
    o.clock = [this] { return now; };
    o.log = [this](const std::string& line) { lines.push_back(line); };
    return o;
  }
};

TEST(DropCounter, CountsEveryDropAndLogsTheFirstTenThenOneLinePerSecond) {
  Rig rig;
  DropCounter drops(rig.counters, rig.options());
  int described = 0;
  const auto describe = [&] {
    ++described;
    return std::string("state vehicle 1: non-finite in roll_rad");
  };
  // 100 drops 1 ms apart: 0.1 s, so only the first ten are logged.
  for (int i = 0; i < 100; ++i) {
    drops.drop(describe);
    rig.now += 1ms;
  }
  EXPECT_EQ(drops.total(), 100u);
  EXPECT_EQ(rig.counters.samples_dropped.load(), 100u);
  ASSERT_EQ(rig.lines.size(), 10u);
  EXPECT_EQ(described, 10);  // described only when logged
  EXPECT_EQ(rig.lines[0], "dropped state vehicle 1: non-finite in roll_rad (1 dropped so far)");
  EXPECT_EQ(rig.lines[9], "dropped state vehicle 1: non-finite in roll_rad (10 dropped so far)");
  // The next line comes once a second has passed since the tenth (at 1009 ms after the first
  // drop, the 1010th drop), naming the 999 drops in between that no line named.
  for (int i = 100; i < 3000; ++i) {
    drops.drop(describe);
    rig.now += 1ms;
  }
  ASSERT_EQ(rig.lines.size(), 12u);
  EXPECT_EQ(rig.lines[10],
            "dropped state vehicle 1: non-finite in roll_rad (1010 dropped so far, 999 not logged "
            "since the last line)");
  EXPECT_EQ(rig.lines[11],
            "dropped state vehicle 1: non-finite in roll_rad (2010 dropped so far, 999 not logged "
            "since the last line)");
  EXPECT_EQ(rig.counters.samples_dropped.load(), 3000u);
  // After a quiet spell the next drop is logged at once.
  rig.now += 5s;
  EXPECT_TRUE(drops.drop(describe));
  EXPECT_EQ(rig.lines.size(), 13u);
}

TEST(DropCounter, DegradedFromADropUntilTwoSecondsWithoutOne) {
  Rig rig;
  rig.counters.set_state(health::ProcessState::kRunning, "serving");
  DropCounter drops(rig.counters, rig.options());
  drops.tick();
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kRunning);
  drops.drop([] { return std::string("x"); });
  EXPECT_TRUE(drops.degraded());
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kDegraded);
  EXPECT_EQ(rig.counters.detail(), "dropping bad samples");
  rig.now += 1500ms;
  drops.drop([] { return std::string("x"); });  // restarts the hold
  rig.now += 2s;
  drops.tick();  // exactly 2 s since the last drop: still degraded
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kDegraded);
  rig.now += 1ms;
  drops.tick();
  EXPECT_FALSE(drops.degraded());
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kRunning);
  EXPECT_EQ(rig.counters.detail(), "serving");
}

// next_due is what a node's loop sleeps until: tick() keeps the latch a nanosecond before it
// and clears it at it; nothing latched, nothing is due.
TEST(DropCounter, NextDueIsTheFirstInstantTheLatchClears) {
  Rig rig;
  DropCounter drops(rig.counters, rig.options());
  EXPECT_EQ(drops.next_due(), std::chrono::steady_clock::time_point::max());
  drops.drop([] { return std::string("x"); });
  const auto due = drops.next_due();
  EXPECT_GT(due, rig.now + 2s);
  rig.now = due - 1ns;
  drops.tick();
  EXPECT_TRUE(drops.degraded());
  rig.now = due;
  drops.tick();
  EXPECT_FALSE(drops.degraded());
  EXPECT_EQ(drops.next_due(), std::chrono::steady_clock::time_point::max());
}

TEST(DropCounter, WithoutALatchTheStateNeverChanges) {
  Rig rig;
  rig.counters.set_state(health::ProcessState::kRunning, "scenario x");
  DropCounter drops(rig.counters, rig.options(""));
  for (int i = 0; i < 5; ++i) drops.drop([] { return std::string("x"); });
  drops.tick();
  EXPECT_FALSE(drops.degraded());
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kRunning);
  EXPECT_EQ(rig.counters.detail(), "scenario x");
  EXPECT_EQ(rig.counters.samples_dropped.load(), 5u);
}

TEST(DropCounter, ACoreTotalCountsItsIncrease) {
  Rig rig;
  DropCounter drops(rig.counters, rig.options());
  rig.counters.set_state(health::ProcessState::kRunning, "serving");
  EXPECT_FALSE(drops.count_total(0, [] { return std::string("none"); }));  // nothing new
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kRunning);
  EXPECT_TRUE(drops.count_total(3, [] { return std::string("input samples"); }));
  EXPECT_EQ(drops.total(), 3u);
  EXPECT_EQ(rig.counters.samples_dropped.load(), 3u);
  EXPECT_FALSE(drops.count_total(3, [] { return std::string("input samples"); }));
  EXPECT_EQ(rig.lines.size(), 1u);
  EXPECT_EQ(rig.lines[0], "dropped input samples (3 dropped so far)");
  // A jump past the first ten: logged (it begins within them), then throttled.
  EXPECT_TRUE(drops.count_total(50, [] { return std::string("input samples"); }));
  rig.now += 10ms;
  EXPECT_FALSE(drops.count_total(60, [] { return std::string("input samples"); }));
  rig.now += 1s;
  EXPECT_TRUE(drops.count_total(61, [] { return std::string("input samples"); }));
  EXPECT_EQ(rig.lines.back(),
            "dropped input samples (61 dropped so far, 10 not logged since the "
            "last line)");
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kDegraded);
}

TEST(DropCounter, RefusedBelowTheNodeLatchesAndLogsWithoutCountingTwice) {
  Rig rig;
  rig.counters.set_state(health::ProcessState::kRunning, "serving");
  DropCounter drops(rig.counters, rig.options());
  std::uint64_t refused = 4;  // refused before the watch began: not this node's news
  drops.watch_refused([&] { return refused; }, "undecodable VehicleState samples");
  drops.tick();
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kRunning);
  EXPECT_TRUE(rig.lines.empty());
  // The reader refuses 3 more, counting them in health itself (as Reader::take_each does).
  refused += 3;
  rig.counters.samples_dropped += 3;
  drops.tick();
  EXPECT_EQ(rig.counters.samples_dropped.load(), 3u);  // not counted a second time
  EXPECT_EQ(drops.total(), 3u);
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kDegraded);
  ASSERT_EQ(rig.lines.size(), 1u);
  EXPECT_EQ(rig.lines[0], "dropped 3 undecodable VehicleState samples (3 dropped so far)");
  // A core's own total is still counted by its increase.
  EXPECT_TRUE(drops.count_total(2, [] { return std::string("input samples"); }));
  EXPECT_EQ(drops.total(), 5u);
  EXPECT_EQ(rig.counters.samples_dropped.load(), 5u);
  rig.now += 2001ms;
  drops.tick();
  EXPECT_EQ(rig.counters.state(), health::ProcessState::kRunning);
}

}  // namespace
}  // namespace leanguard::dds
