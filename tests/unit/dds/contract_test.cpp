// The contract check (components/common/dds/contract.hpp): a peer's health announcing another
// contract version or hash is refused by name, once per writer, and never handed on as a peer's
// health; a peer of this build's contract is; a node's ContractWatch is DEGRADED while a
// refused peer is on the bus and RUNNING again once it is gone; another version's shorter
// health is still read as far as its stable prefix.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "components/common/dds/clock.hpp"
#include "components/common/dds/contract.hpp"
#include "components/common/dds/endpoints.hpp"
#include "components/common/dds/event_loop.hpp"
#include "components/common/dds/health_publisher.hpp"
#include "components/common/dds/peer_health.hpp"
#include "tests/unit/dds/dds_test_support.hpp"

namespace {

namespace dds = leanguard::dds;
namespace msg = leanguard::msg;
using leanguard::health::ProcessState;

msg::ComponentHealth health_of(const std::string& name, std::uint32_t instance,
                               std::uint32_t version, std::uint64_t hash) {
  msg::ComponentHealth h;
  h.component_name(name);
  h.instance_id(instance);
  h.pid(instance);
  h.contract_version(version);
  h.contract_hash(hash);
  h.state(msg::HEALTH_RUNNING);
  return h;
}

TEST(Contract, ThisBuildsContractIsTheIdlsVersion) {
  // idl/Common.idl: const unsigned long CONTRACT_VERSION = 1.
  EXPECT_EQ(dds::kContract.version, 1u);
  EXPECT_EQ(dds::to_string({1, 0x00ab}), "v1 hash 00000000000000ab");
}

TEST(Contract, RefusesAnotherVersionOrHashByName) {
  const dds::Contract ours{1, 0x1111};
  EXPECT_FALSE(dds::contract_refusal(health_of("road_map", 42, 1, 0x1111), "me", ours));
  const auto version = dds::contract_refusal(health_of("road_map", 42, 2, 0x1111), "me", ours);
  ASSERT_TRUE(version);
  EXPECT_EQ(*version,
            "road_map (instance 42) speaks contract v2 hash 0000000000001111, this process (me) "
            "v1 hash 0000000000001111: refused");
  const auto hash = dds::contract_refusal(health_of("plant", 7, 1, 0x2222), "me", ours);
  ASSERT_TRUE(hash);
  EXPECT_NE(hash->find("plant (instance 7) speaks contract v1 hash 0000000000002222"),
            std::string::npos)
      << *hash;
}

// A second participant writes health with a contract version this build does not speak, then
// one with this build's: only the second reaches on_sample, the first is refused once.
TEST(Contract, PeerHealthRefusesAnotherVersionOnceAndHandsOnOnlyOurs) {
  dds::Participant peer(leanguard::testing::localhost_config());
  dds::Participant self(leanguard::testing::localhost_config());
  dds::Writer<msg::ComponentHealth> foreign_writer(peer);
  dds::Writer<msg::ComponentHealth> our_writer(peer);
  dds::PeerHealth peers(self, nullptr, "contract_test");
  ASSERT_TRUE(foreign_writer.wait_for_readers(1, std::chrono::seconds(10)));
  ASSERT_TRUE(our_writer.wait_for_readers(1, std::chrono::seconds(10)));

  auto foreign = health_of("old_node", 9, dds::kContract.version + 1, dds::kContract.hash);
  auto ours = health_of("new_node", 10, dds::kContract.version, dds::kContract.hash);
  std::vector<std::string> accepted;
  std::vector<std::string> refused;
  // Takes until `done` holds, at most 10 s.
  const auto take_until = [&](const auto& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!done() && std::chrono::steady_clock::now() < deadline) {
      peers.take(
          [&](const msg::ComponentHealth& h) {
            accepted.push_back(h.component_name().to_string());
          },
          [&](const msg::ComponentHealth&, const std::string& text) { refused.push_back(text); });
    }
  };
  ASSERT_TRUE(foreign_writer.write(foreign));
  take_until([&] { return !refused.empty(); });
  ASSERT_EQ(refused.size(), 1u);
  // Two more from the same writer, then ours.
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(foreign_writer.write(foreign));
  ASSERT_TRUE(foreign_writer.wait_for_acknowledgments(std::chrono::seconds(5)));
  ASSERT_TRUE(our_writer.write(ours));
  take_until([&] { return !accepted.empty(); });
  ASSERT_EQ(accepted, std::vector<std::string>{"new_node"});
  EXPECT_EQ(refused.size(), 1u);  // three samples, one writer: one refusal
  EXPECT_NE(refused[0].find("old_node (instance 9) speaks contract v" +
                            std::to_string(dds::kContract.version + 1)),
            std::string::npos)
      << refused[0];
  EXPECT_FALSE(peers.serving("old_node", 0));
  EXPECT_TRUE(peers.serving("new_node", 0));
}

// A node's watch: DEGRADED naming the foreign peer while its health writer is on the bus,
// RUNNING once it is deleted.
TEST(Contract, WatchIsDegradedWhileAForeignPeerIsOnTheBus) {
  dds::Participant self(leanguard::testing::localhost_config());
  leanguard::health::HealthCounters counters;
  counters.set_state(ProcessState::kRunning, "fine");
  dds::EventLoop loop;
  dds::ContractWatch watch(self, counters, "contract_test");

  auto peer = std::make_unique<dds::Participant>(leanguard::testing::localhost_config());
  auto writer = std::make_unique<dds::Writer<msg::ComponentHealth>>(*peer);
  auto foreign = health_of("old_node", 9, dds::kContract.version, dds::kContract.hash ^ 1);
  const auto start = std::chrono::steady_clock::now();
  bool degraded_seen = false;
  bool written = false;
  std::string degraded_detail;
  loop.on_wake([&] {
    if (!written && writer->matched_readers() > 0) written = writer->write(foreign);
    if (!degraded_seen && counters.state() == ProcessState::kDegraded) {
      degraded_seen = true;
      degraded_detail = counters.detail();
      writer.reset();  // the foreign peer leaves
      peer.reset();
    }
    if (degraded_seen && counters.state() == ProcessState::kRunning) loop.request_stop();
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(20)) loop.request_stop();
    return dds::monotonic_ns() + 20'000'000;  // the test looks every 20 ms
  });
  loop.run();
  ASSERT_TRUE(degraded_seen);
  EXPECT_NE(degraded_detail.find("contract mismatch: old_node (instance 9) " +
                                 dds::to_string({dds::kContract.version, dds::kContract.hash ^ 1})),
            std::string::npos)
      << degraded_detail;
  EXPECT_EQ(counters.state(), ProcessState::kRunning);
  EXPECT_EQ(counters.detail(), "fine");
  EXPECT_EQ(watch.refused(), 1u);
}

}  // namespace

namespace {

// The health of another version, shorter than ours (its later members fewer): this build's
// type does not decode it, yet its stable prefix is read, so that the peer is refused by name;
// a short health that claims our own contract is malformed and is refused as undecodable.
TEST(Contract, AShorterHealthOfAnotherContractIsReadAsFarAsItsPrefix) {
  using PubSubType = dds::TopicTraits<msg::ComponentHealth>::PubSubType;
  const auto truncated = [](msg::ComponentHealth h) {
    PubSubType type;
    auto payload = std::make_unique<eprosima::fastrtps::rtps::SerializedPayload_t>(
        type.getSerializedSizeProvider(&h)());
    EXPECT_TRUE(type.serialize(&h, payload.get()));
    payload->length /= 2;  // the prefix is in the first 50 bytes of a few hundred
    return payload;
  };
  PubSubType type;
  auto other = health_of("old_node", 9, dds::kContract.version + 1, 0x1234);
  other.host("a host name long enough to be cut");
  msg::ComponentHealth read;
  ASSERT_TRUE(type.deserialize(truncated(other).get(), &read));
  EXPECT_EQ(read.contract_version(), dds::kContract.version + 1);
  EXPECT_EQ(read.contract_hash(), 0x1234u);
  EXPECT_EQ(read.component_name().to_string(), "old_node");
  EXPECT_EQ(read.instance_id(), 9u);
  EXPECT_EQ(read.host().to_string(), "");  // past the prefix: not read
  EXPECT_TRUE(dds::contract_refusal(read, "me"));

  auto ours = health_of("new_node", 10, dds::kContract.version, dds::kContract.hash);
  EXPECT_FALSE(type.deserialize(truncated(ours).get(), &read));
}

}  // namespace
