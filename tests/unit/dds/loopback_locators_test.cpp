// What a participant on a localhost profile actually announces to its peers, read through Fast
// DDS's discovery API from a second participant: on the default profile every locator
// (discovery and user data, participant and endpoints) is UDP on 127.0.0.1; on localhost_shm
// every one is shared memory; on localhost_udp every unicast locator is 127.0.0.1 or shared
// memory; none has an IP multicast locator. This is what other processes would be told to send
// to, so it is the contract.
#include <gtest/gtest.h>

#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <condition_variable>
#include <mutex>

#include "components/common/dds/endpoints.hpp"
#include "tests/unit/dds/dds_test_support.hpp"

namespace {

using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::RemoteLocatorList;

struct Announced {
  std::vector<Locator_t> unicast;
  std::vector<Locator_t> multicast;
};

class DiscoveryRecorder : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      eprosima::fastdds::dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT)
      return;
    std::lock_guard lock(mutex);
    add(info.info.metatraffic_locators);
    add(info.info.default_locators);
    ++participants;
    changed.notify_all();
  }
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    std::lock_guard lock(mutex);
    add(info.info.remote_locators());
    ++writers;
    changed.notify_all();
  }
  void add(const RemoteLocatorList& list) {
    for (const auto& l : list.unicast) announced.unicast.push_back(l);
    for (const auto& l : list.multicast) announced.multicast.push_back(l);
  }

  std::mutex mutex;
  std::condition_variable changed;
  Announced announced;
  int participants = 0;
  int writers = 0;
};

}  // namespace

// Announced locators of a participant on `profile`, as a second one on the same profile sees.
Announced announced_on(const std::string& profile) {
  auto config = leanguard::testing::localhost_config();
  config.profile_name = profile;
  leanguard::dds::Participant observed(config);
  leanguard::dds::Writer<leanguard::msg::VehicleState> writer(observed);

  DiscoveryRecorder recorder;
  leanguard::dds::Participant observer(config, &recorder);
  leanguard::dds::Reader<leanguard::msg::VehicleState> reader(
      observer);  // makes the writer announce to it
  {
    std::unique_lock lock(recorder.mutex);
    EXPECT_TRUE(recorder.changed.wait_for(
        lock, std::chrono::seconds(15),
        [&] { return recorder.participants >= 1 && recorder.writers >= 1; }))
        << profile << ": the second participant never discovered the first";
  }
  observer.get().set_listener(nullptr);
  std::lock_guard lock(recorder.mutex);
  return recorder.announced;
}

TEST(LoopbackLocators, DefaultProfileAnnouncesOnlyLoopbackUdp) {
  const Announced announced = announced_on("localhost");
  ASSERT_FALSE(announced.unicast.empty());
  for (const auto& locator : announced.unicast) {
    ASSERT_EQ(locator.kind, LOCATOR_KIND_UDPv4) << IPLocator::ip_to_string(locator);
    EXPECT_EQ(IPLocator::toIPv4string(locator), "127.0.0.1");
  }
  for (const auto& locator : announced.multicast) {
    ADD_FAILURE() << "multicast locator announced: " << IPLocator::ip_to_string(locator);
  }
}

TEST(LoopbackLocators, ShmProfileAnnouncesOnlySharedMemory) {
  const Announced announced = announced_on("localhost_shm");
  ASSERT_FALSE(announced.unicast.empty());
  for (const auto& locator : announced.unicast)
    EXPECT_EQ(locator.kind, LOCATOR_KIND_SHM) << IPLocator::ip_to_string(locator);
  // Shared memory's discovery "multicast" is a segment on this host, not an IP group.
  for (const auto& locator : announced.multicast)
    EXPECT_EQ(locator.kind, LOCATOR_KIND_SHM) << IPLocator::ip_to_string(locator);
}

TEST(LoopbackLocators, UdpProfileAnnouncesOnlyLoopbackAndSharedMemory) {
  const Announced announced = announced_on("localhost_udp");
  ASSERT_FALSE(announced.unicast.empty());
  bool saw_udp = false;
  bool saw_shm = false;
  for (const auto& locator : announced.unicast) {
    if (locator.kind == LOCATOR_KIND_SHM) {
      saw_shm = true;
      continue;
    }
    ASSERT_EQ(locator.kind, LOCATOR_KIND_UDPv4) << IPLocator::ip_to_string(locator);
    EXPECT_EQ(IPLocator::toIPv4string(locator), "127.0.0.1");
    saw_udp = true;
  }
  EXPECT_TRUE(saw_udp) << "discovery is expected over UDP on 127.0.0.1";
  EXPECT_TRUE(saw_shm) << "shared memory is expected to be offered too";
  for (const auto& locator : announced.multicast) {
    ADD_FAILURE() << "multicast locator announced: " << IPLocator::ip_to_string(locator);
  }
}
