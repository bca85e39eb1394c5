// Typed endpoints and the node loop between two participants of this process: samples arrive
// whole with their keys, publish stamps are filled in, counters count, condition handlers run
// in the loop's thread, data handlers in Fast DDS's delivering thread but never at the same time
// as any other handler, never before or after run(), and the loop stops on request.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <map>
#include <set>
#include <thread>
#include <vector>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/event_loop.hpp"
#include "tests/unit/dds/dds_test_support.hpp"

using leanguard::dds::EventLoop;
using leanguard::dds::monotonic_ns;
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
  loop.on_wake([&] {
    ++wakes;
    return EventLoop::kNothingDue;  // only the stop request can end this wait
  });
  const auto start = std::chrono::steady_clock::now();
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    loop.request_stop();
  });
  loop.run();
  stopper.join();
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_LT(elapsed, std::chrono::seconds(5));
  EXPECT_GE(wakes, 1);
}

// No idle polling: the loop wakes at the instant its wake handler said (not before), and with
// nothing due it sleeps until something happens. Its wake handlers run once when run() starts
// (to plan), then once per wake-up.
TEST(EventLoop, SleepsUntilTheDueInstantAndNotOtherwise) {
  EventLoop loop;
  std::vector<std::int64_t> wakes_ns;
  const std::int64_t due_ns = monotonic_ns() + 200'000'000;
  loop.on_wake([&] {
    wakes_ns.push_back(monotonic_ns());
    return wakes_ns.size() == 1 ? due_ns : EventLoop::kNothingDue;
  });
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    loop.request_stop();
  });
  loop.run();
  stopper.join();
  // Planning, the due instant, the stop: nothing else in 0.8 s.
  ASSERT_EQ(wakes_ns.size(), 3u);
  EXPECT_GE(wakes_ns[1], due_ns);
  EXPECT_LT(wakes_ns[1], due_ns + 150'000'000);  // a loaded 2-core VM's scheduling, at most
  EXPECT_GE(wakes_ns[2], due_ns + 500'000'000);
}

// wake_by wakes a sleeping loop only when the instant it names comes before the one the loop
// sleeps until; wake_now always does.
TEST(EventLoop, WakeByWakesOnlyForSoonerWork) {
  EventLoop loop;
  std::atomic<int> wakes{0};
  const std::int64_t far_ns = monotonic_ns() + 60'000'000'000;
  loop.on_wake([&] {
    ++wakes;
    return far_ns;
  });
  std::thread other([&] {
    const auto settle = [] { std::this_thread::sleep_for(std::chrono::milliseconds(150)); };
    settle();
    const int planned = wakes;
    loop.wake_by(far_ns + 1);  // later than planned: no wake-up
    settle();
    EXPECT_EQ(wakes, planned);
    loop.wake_by(far_ns - 1);  // sooner: the handlers plan again
    settle();
    EXPECT_EQ(wakes, planned + 1);
    loop.wake_now();
    settle();
    EXPECT_EQ(wakes, planned + 2);
    loop.request_stop();
  });
  loop.run();
  other.join();
}

// on_data: every sample is handled once, in order, whether it came before run() (taken by run()
// itself) or during it (in the delivering thread); handlers never overlap each other or the
// loop's wake handlers; nothing is handled after run() returned.
TEST(EventLoop, DataHandlersRunInTheDeliveringThreadUnderTheNodeLock) {
  Participant sender(leanguard::testing::localhost_config(leanguard::dds::TimingMode::kLockstep));
  Participant receiver(leanguard::testing::localhost_config(leanguard::dds::TimingMode::kLockstep));
  Writer<msg::RoadPosition> positions_out(sender);
  Writer<msg::RiskAssessment> risks_out(sender);
  Reader<msg::RoadPosition> positions_in(receiver);
  Reader<msg::RiskAssessment> risks_in(receiver);
  ASSERT_TRUE(positions_out.wait_for_readers(1, std::chrono::seconds(15)));
  ASSERT_TRUE(risks_out.wait_for_readers(1, std::chrono::seconds(15)));
  ASSERT_TRUE(positions_in.wait_for_writers(1, std::chrono::seconds(15)));
  ASSERT_TRUE(risks_in.wait_for_writers(1, std::chrono::seconds(15)));

  EventLoop loop;
  std::atomic<int> inside{0};  // handlers running right now
  std::atomic<int> overlaps{0};
  std::atomic<bool> loop_running{false};
  std::atomic<int> handled_before_run{0};
  std::set<std::thread::id> data_threads;  // written by handlers only: guarded by the node lock
  std::atomic<std::uint64_t> last_position{0}, last_risk{0};
  int positions = 0, risks = 0, out_of_order = 0;
  const auto enter = [&] {
    if (inside.fetch_add(1) != 0) ++overlaps;
    if (!loop_running) ++handled_before_run;
  };
  // One handler per reader, the same for both: takes all, checks the order, widens overlaps.
  const auto handle_all = [&](auto& reader, std::atomic<std::uint64_t>& last, int& count) {
    enter();
    data_threads.insert(std::this_thread::get_id());
    reader.take_each([&](const auto& sample, const auto&) {
      if (sample.header().source_seq() != last + 1) ++out_of_order;
      last = sample.header().source_seq();
      ++count;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    });
    --inside;
  };
  loop.on_data(positions_in, [&] { handle_all(positions_in, last_position, positions); });
  loop.on_data(risks_in, [&] { handle_all(risks_in, last_risk, risks); });
  loop.on_wake([&] {  // due again 2 ms on: wake handlers often, to give overlaps a chance
    if (inside.fetch_add(1) != 0) ++overlaps;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    --inside;
    return monotonic_ns() + 2'000'000;
  });

  constexpr std::uint64_t kBefore = 20, kTotal = 200;
  std::uint64_t seq = 0;
  const auto write_both = [&](std::uint64_t n) {
    msg::RoadPosition p;
    msg::RiskAssessment r;
    p.vehicle_id(3);
    r.vehicle_id(3);
    p.status(msg::MATCH_ON_MAP);
    for (std::uint64_t i = 0; i < n; ++i) {
      ++seq;
      p.header().source_seq(seq);
      r.header().source_seq(seq);
      ASSERT_TRUE(positions_out.write(p));
      ASSERT_TRUE(risks_out.write(r));
    }
  };
  write_both(kBefore);  // before run(): waiting in the readers
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(handled_before_run.load(), 0) << "a data handler ran before run()";

  const auto loop_thread = std::this_thread::get_id();
  std::thread feeder([&] {
    // Once run() took what came before it, the rest is handled as it arrives.
    while (last_position < kBefore || last_risk < kBefore)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (std::uint64_t k = kBefore; k < kTotal; k += 10) {
      write_both(10);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (int i = 0; i < 1500 && (last_position < kTotal || last_risk < kTotal); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    loop.request_stop();
  });
  loop_running = true;
  loop.run();
  loop_running = false;
  feeder.join();

  EXPECT_EQ(overlaps.load(), 0);
  EXPECT_EQ(out_of_order, 0);
  EXPECT_EQ(positions, static_cast<int>(kTotal));
  EXPECT_EQ(risks, static_cast<int>(kTotal));
  EXPECT_TRUE(data_threads.size() > 1 || data_threads.count(loop_thread) == 0)
      << "every data handler ran in the loop's own thread";

  const int handled = positions + risks;
  write_both(10);  // after run(): nobody handles these
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(positions + risks, handled);
}

// kLoopThread (lockstep nodes): on_data handlers run in run()'s own thread, never in Fast DDS's,
// so a reliable write from a handler can wait for acknowledgements without blocking their
// receipt.
TEST(EventLoop, LoopThreadDispatchRunsDataHandlersInTheLoopThread) {
  Participant sender(leanguard::testing::localhost_config(leanguard::dds::TimingMode::kLockstep));
  Participant receiver(leanguard::testing::localhost_config(leanguard::dds::TimingMode::kLockstep));
  Writer<msg::RoadPosition> out(sender);
  Reader<msg::RoadPosition> in(receiver);
  ASSERT_TRUE(out.wait_for_readers(1, std::chrono::seconds(15)));
  ASSERT_TRUE(in.wait_for_writers(1, std::chrono::seconds(15)));

  EventLoop loop(leanguard::dds::DataDispatch::kLoopThread);
  const auto loop_thread = std::this_thread::get_id();
  int received = 0, elsewhere = 0;
  loop.on_data(in, [&] {
    if (std::this_thread::get_id() != loop_thread) ++elsewhere;
    in.take_each([&](const msg::RoadPosition&, const auto&) {
      if (++received == 50) loop.request_stop();
    });
  });
  std::thread feeder([&] {
    msg::RoadPosition p;
    for (std::uint64_t seq = 1; seq <= 50; ++seq) {
      p.header().source_seq(seq);
      out.write(p);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    for (int i = 0; i < 1500 && !loop.stop_requested(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    loop.request_stop();
  });
  loop.run();
  feeder.join();
  EXPECT_EQ(received, 50);
  EXPECT_EQ(elsewhere, 0);
}
