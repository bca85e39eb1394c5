// A sample whose bytes the generated deserializer throws on (an encapsulation that is not CDR,
// a boolean byte other than 0 or 1), written by a foreign process with the wire type's name, is
// dropped and counted by the reader, and the next good sample still arrives: nothing escapes
// take() into the node (the fuzz targets' first finding, tests/fuzz/corpus/wire_*/).
#include <gtest/gtest.h>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "components/common/dds/endpoints.hpp"
#include "tests/unit/dds/dds_test_support.hpp"

namespace {

namespace dds = leanguard::dds;
namespace msg = leanguard::msg;
using eprosima::fastrtps::rtps::SerializedPayload_t;

// What a forging writer sends: the key it announces, and the payload's bytes as they are.
template <class Message>
struct Forged {
  Message keyed;
  std::vector<std::uint8_t> bytes;
};

// The generated type under the contract's name (topics.hpp), but writing the forged bytes
// unchanged.
template <class Message, class Generated>
class ForgingType : public Generated {
 public:
  ForgingType() { this->setName(std::string(dds::TopicTraits<Message>::type_name).c_str()); }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& forged = *static_cast<Forged<Message>*>(data);
    std::memcpy(payload->data, forged.bytes.data(), forged.bytes.size());
    payload->length = static_cast<std::uint32_t>(forged.bytes.size());
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] {
      return static_cast<std::uint32_t>(static_cast<Forged<Message>*>(data)->bytes.size());
    };
  }
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override {
    return Generated::getKey(&static_cast<Forged<Message>*>(data)->keyed, handle, force_md5);
  }
};

template <class Message>
std::vector<std::uint8_t> serialized(Message message) {
  typename dds::TopicTraits<Message>::PubSubType type;
  SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&message, &payload));
  return {payload.data, payload.data + payload.length};
}

// Sends `bad` then `good` (both for vehicle 1) from a participant of its own with a forging
// writer, and returns what the project's Reader took and counted.
template <class Message>
std::vector<Message> receive_after_forged(std::vector<std::uint8_t> bad, const Message& good,
                                          leanguard::health::HealthCounters& counts) {
  using Generated = typename dds::TopicTraits<Message>::PubSubType::Generated;
  dds::Participant receiver(leanguard::testing::localhost_config(dds::TimingMode::kLockstep));
  dds::Reader<Message> reader(receiver, &counts);

  dds::Participant forger(leanguard::testing::localhost_config(dds::TimingMode::kLockstep));
  eprosima::fastdds::dds::TypeSupport type(new ForgingType<Message, Generated>());
  EXPECT_EQ(type.register_type(&forger.get()), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  auto* topic =
      forger.get().create_topic(std::string(dds::TopicTraits<Message>::topic_name),
                                type.get_type_name(), eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  EXPECT_NE(topic, nullptr);
  auto* writer = forger.publisher().create_datawriter_with_profile(
      topic, dds::qos_profile_name<Message>(dds::TimingMode::kLockstep));
  EXPECT_NE(writer, nullptr);
  EXPECT_TRUE(reader.wait_for_writers(1, std::chrono::seconds(15)));
  // Volatile: the writer sends only to readers it has matched itself.
  const auto matched_by = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  eprosima::fastdds::dds::PublicationMatchedStatus matched;
  while (writer->get_publication_matched_status(matched) ==
             eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
         matched.current_count < 1 && std::chrono::steady_clock::now() < matched_by) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(matched.current_count, 1);

  Forged<Message> forged{good, std::move(bad)};
  EXPECT_TRUE(writer->write(&forged));
  forged.bytes = serialized(good);
  EXPECT_TRUE(writer->write(&forged));
  EXPECT_EQ(writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(15, 0)),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);

  std::vector<Message> taken;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (taken.empty() && std::chrono::steady_clock::now() < deadline) {
    reader.take_each([&](const Message& m, const auto&) { taken.push_back(m); });
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  reader.take_each([&](const Message& m, const auto&) { taken.push_back(m); });
  EXPECT_EQ(reader.undecodable(), 1u);
  forger.publisher().delete_datawriter(writer);
  forger.get().delete_topic(topic);
  return taken;
}

TEST(ForgedSamples, AnEncapsulationThatIsNotCdrIsDroppedAndCounted) {
  msg::VehicleState good;
  good.vehicle_id(1);
  good.header().source_seq(2);
  good.speed_mps(12.5);
  std::vector<std::uint8_t> bad = serialized(good);
  bad[1] = 0x0b;  // encapsulation kind: none of CDR_BE, CDR_LE, PL_CDR_*
  leanguard::health::HealthCounters counts;
  const auto taken = receive_after_forged(bad, good, counts);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].header().source_seq(), 2u);
  EXPECT_EQ(taken[0].speed_mps(), 12.5);
  EXPECT_EQ(counts.samples_in.load(), 1u);
  EXPECT_EQ(counts.samples_dropped.load(), 1u);
}

TEST(ForgedSamples, ABooleanByteOtherThanZeroOrOneIsDroppedAndCounted) {
  msg::RiderCommand good;
  good.vehicle_id(1);
  good.header().source_seq(2);
  good.steer_rad(0.05);
  msg::RiderCommand flagged = good;
  flagged.override_steer(true);
  // The one byte in which the two serializations differ is override_steer's.
  std::vector<std::uint8_t> bad = serialized(flagged);
  const std::vector<std::uint8_t> plain = serialized(good);
  ASSERT_EQ(bad.size(), plain.size());
  int differing = 0;
  for (std::size_t i = 0; i < bad.size(); ++i) {
    if (bad[i] != plain[i]) {
      bad[i] = 2;
      ++differing;
    }
  }
  ASSERT_EQ(differing, 1);
  leanguard::health::HealthCounters counts;
  const auto taken = receive_after_forged(bad, good, counts);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].header().source_seq(), 2u);
  EXPECT_FALSE(taken[0].override_steer());
  EXPECT_EQ(counts.samples_dropped.load(), 1u);
}

}  // namespace
