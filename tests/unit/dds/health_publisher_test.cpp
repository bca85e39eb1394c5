// The health topic as a second participant sees it: the process's identity, the counters the
// node set (not some other numbers), one more publication each time, a state change published
// at once, and a last STOPPING word.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/event_loop.hpp"
#include "components/common/dds/health_publisher.hpp"
#include "tests/unit/dds/dds_test_support.hpp"

namespace msg = leanguard::msg;
using leanguard::health::ProcessState;

TEST(HealthPublisher, PublishesIdentityCountersAndStates) {
  leanguard::dds::Participant node(leanguard::testing::localhost_config());
  leanguard::dds::Participant monitor(leanguard::testing::localhost_config());
  leanguard::dds::Reader<msg::ComponentHealth> reader(monitor);

  leanguard::health::HealthCounters counters;
  counters.samples_in = 41;
  counters.samples_out = 40;
  counters.samples_dropped = 1;
  counters.vehicles = 3;
  for (int i = 1; i <= 100; ++i) counters.latency_us.record(i);
  auto publisher = std::make_unique<leanguard::dds::HealthPublisher>(
      node, "road_map", counters, std::chrono::milliseconds(100));

  std::vector<msg::ComponentHealth> samples;
  leanguard::dds::EventLoop loop;
  bool stopping_seen = false;
  loop.on_condition(reader.data_condition(), [&] {
    reader.take_each([&](const msg::ComponentHealth& h, const auto&) {
      samples.push_back(h);
      if (h.state() == msg::HEALTH_STOPPING) stopping_seen = true;
    });
  });
  const auto start = std::chrono::steady_clock::now();
  bool running_set = false;
  loop.on_wake([&] {
    const auto elapsed = std::chrono::steady_clock::now() - start;
    if (!running_set && samples.size() >= 3) {
      counters.set_state(ProcessState::kRunning, "all good");
      running_set = true;
    }
    if (running_set && publisher && samples.back().state() == msg::HEALTH_RUNNING &&
        samples.size() >= 6) {
      publisher.reset();  // sends STOPPING
    }
    if (stopping_seen || elapsed > std::chrono::seconds(20)) loop.request_stop();
    return leanguard::dds::monotonic_ns() + 20'000'000;  // woken by the samples, and so on
  });
  loop.run();

  ASSERT_TRUE(stopping_seen) << samples.size() << " samples";
  ASSERT_GE(samples.size(), 6u);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& h = samples[i];
    EXPECT_EQ(std::string(h.component_name()), "road_map");
    EXPECT_EQ(h.pid(), static_cast<std::uint32_t>(getpid()));
    EXPECT_EQ(h.instance_id(), static_cast<std::uint32_t>(getpid()));
    EXPECT_EQ(h.samples_in(), 41u);
    EXPECT_EQ(h.samples_out(), 40u);
    EXPECT_EQ(h.samples_dropped(), 1u);
    EXPECT_EQ(h.vehicles(), 3u);
    EXPECT_EQ(h.latency_p50_us(), 50.0);
    EXPECT_EQ(h.latency_max_us(), 100.0);
    if (i > 0) {
      EXPECT_EQ(h.header().source_seq(), samples[i - 1].header().source_seq() + 1);
      EXPECT_GE(h.uptime_s(), samples[i - 1].uptime_s());
    }
  }
  EXPECT_EQ(samples.front().state(), msg::HEALTH_STARTING);
  EXPECT_EQ(samples.back().state(), msg::HEALTH_STOPPING);
  bool running_with_detail = false;
  for (const auto& h : samples) {
    running_with_detail |=
        h.state() == msg::HEALTH_RUNNING && std::string(h.detail()) == "all good";
  }
  EXPECT_TRUE(running_with_detail);
}

namespace {

// The voluntary context switches of this process's thread named `name`, or -1 if none is.
long voluntary_switches_of_thread(const std::string& name) {
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(task.path() / "comm");
    std::string thread_name;
    std::getline(comm, thread_name);
    if (thread_name != name) continue;
    std::ifstream status(task.path() / "status");
    for (std::string line; std::getline(status, line);) {
      const std::string key = "voluntary_ctxt_switches:";
      if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
    }
  }
  return -1;
}

}  // namespace

// With a period far longer than the test, only state changes make publications: each one is
// published (without waiting for the period), and in between the publisher's thread sleeps
// instead of polling the counters.
TEST(HealthPublisher, PublishesStateChangesAtOnceAndOtherwiseSleeps) {
  leanguard::dds::Participant node(leanguard::testing::localhost_config());
  leanguard::dds::Participant monitor(leanguard::testing::localhost_config());
  leanguard::dds::Reader<msg::ComponentHealth> reader(monitor);
  leanguard::health::HealthCounters counters;
  auto publisher = std::make_unique<leanguard::dds::HealthPublisher>(
      node, "risk_estimator", counters, std::chrono::hours(1));

  // Waits (at most 10 s) until a sample in `state` has been received; the states seen in order.
  std::vector<msg::HealthState> seen;
  auto wait_for = [&](msg::HealthState state) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < until) {
      reader.take_each(
          [&](const msg::ComponentHealth& h, const auto&) { seen.push_back(h.state()); });
      if (!seen.empty() && seen.back() == state) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  };
  ASSERT_TRUE(wait_for(msg::HEALTH_STARTING));

  const long before = voluntary_switches_of_thread("lg_health");
  ASSERT_GE(before, 0) << "no thread named lg_health";
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const long idle_switches = voluntary_switches_of_thread("lg_health") - before;
  EXPECT_LE(idle_switches, 2) << "the publisher's thread woke while nothing changed";

  counters.set_state(ProcessState::kRunning, "a");
  ASSERT_TRUE(wait_for(msg::HEALTH_RUNNING));
  counters.set_state(ProcessState::kRunning, "b");  // the same state: no publication of its own
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // time for one, were it made
  counters.set_state(ProcessState::kDegraded, "c");
  ASSERT_TRUE(wait_for(msg::HEALTH_DEGRADED));
  publisher.reset();
  ASSERT_TRUE(wait_for(msg::HEALTH_STOPPING));
  EXPECT_EQ(seen, (std::vector<msg::HealthState>{msg::HEALTH_STARTING, msg::HEALTH_RUNNING,
                                                 msg::HEALTH_DEGRADED, msg::HEALTH_STOPPING}));
}
