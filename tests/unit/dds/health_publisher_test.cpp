// The health topic as a second participant sees it: the process's identity, the counters the
// node set (not some other numbers), one more publication each time, a state change published
// at once, and a last STOPPING word.
#include <gtest/gtest.h>

#include <unistd.h>

#include <memory>
#include <vector>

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
  });
  loop.run(std::chrono::milliseconds(20));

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
