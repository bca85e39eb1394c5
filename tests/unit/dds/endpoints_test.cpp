// Typed endpoints and the WaitSet loop between two participants of this process: samples
// arrive whole with their keys, publish stamps are filled in, counters count, the loop runs
// handlers only in its own thread and stops on request.
#include <gtest/gtest.h>

#include <map>
#include <thread>

#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/event_loop.hpp"
#include "tests/unit/dds/dds_test_support.hpp"

using leanguard::dds::EventLoop;
using leanguard::dds::Participant;
using leanguard::dds::Reader;
using leanguard::dds::Writer;
namespace msg = leanguard::msg;

TEST(Endpoints, ReliableSamplesArriveWholeWithKeysAndStamps) {
  Participant sender(leanguard::testing::localhost_config(leanguard::dds::TimingMode::kLockstep));
  Participant receiver(leanguard::testing::localhost_config(leanguard::dds::TimingMode::kLockstep));
  leanguard::health::HealthCounters sent_counts;
  leanguard::health::HealthCounters received_counts;
  Writer<msg::RoadPosition> writer(sender, &sent_counts);
  Reader<msg::RoadPosition> reader(receiver, &received_counts);
  ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(15)));
  ASSERT_TRUE(reader.wait_for_writers(1, std::chrono::seconds(15)));

  constexpr int kPerVehicle = 50;
  const std::int64_t before_ns = leanguard::dds::monotonic_ns();
  for (int seq = 1; seq <= kPerVehicle; ++seq) {
    for (std::uint32_t vehicle : {7u, 1000u}) {
      msg::RoadPosition position;
      position.vehicle_id(vehicle);
      position.header().source_seq(static_cast<std::uint64_t>(seq));
      position.s_m(seq * 1.5 + vehicle);
      position.status(msg::MATCH_ON_MAP);
      ASSERT_TRUE(writer.write(position));
    }
  }
  EXPECT_EQ(sent_counts.samples_out.load(), 2u * kPerVehicle);

  EventLoop loop;
  std::map<std::uint32_t, std::uint64_t> last_seq;
  int received = 0;
  const auto loop_thread = std::this_thread::get_id();
  loop.on_condition(reader.data_condition(), [&] {
    EXPECT_EQ(std::this_thread::get_id(), loop_thread);
    reader.take_each([&](const msg::RoadPosition& p, const auto&) {
      ++received;
      const auto seq = p.header().source_seq();
      EXPECT_EQ(seq, last_seq[p.vehicle_id()] + 1) << "vehicle " << p.vehicle_id();
      last_seq[p.vehicle_id()] = seq;
      EXPECT_DOUBLE_EQ(p.s_m(), static_cast<double>(seq) * 1.5 + p.vehicle_id());
      EXPECT_EQ(p.status(), msg::MATCH_ON_MAP);
      EXPECT_GE(p.header().publish_stamp().monotonic_ns(), before_ns);
      EXPECT_GT(p.header().publish_stamp().realtime_ns(), 0);
    });
    if (received == 2 * kPerVehicle) loop.request_stop();
  });
  std::thread watchdog([&] {
    for (int i = 0; i < 150 && !loop.stop_requested(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    loop.request_stop();
  });
  loop.run();
  watchdog.join();
  EXPECT_EQ(received, 2 * kPerVehicle);
  EXPECT_EQ(received_counts.samples_in.load(), 2u * kPerVehicle);
  EXPECT_EQ(last_seq[7], static_cast<std::uint64_t>(kPerVehicle));
  EXPECT_EQ(last_seq[1000], static_cast<std::uint64_t>(kPerVehicle));
}

TEST(EventLoop, StopsPromptlyWhenAskedFromAnotherThread) {
  EventLoop loop;
  int wakes = 0;
  loop.on_wake([&] { ++wakes; });
  const auto start = std::chrono::steady_clock::now();
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    loop.request_stop();
  });
  loop.run(std::chrono::seconds(30));  // only the stop request can end this wait early
  stopper.join();
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_LT(elapsed, std::chrono::seconds(5));
  EXPECT_GE(wakes, 1);
}
