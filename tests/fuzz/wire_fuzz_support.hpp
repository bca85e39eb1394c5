#pragma once
// The wire targets' one step before the node's own code: a payload handed to the type a
// Participant registers, as a DataReader's take() hands it (docs/testing.md, "Fuzzing").

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "components/common/dds/topics.hpp"

namespace leanguard::fuzz {

// The bytes as a DDS reader hands them to the type the project registers for Message
// (dds::TopicTraits, with the encapsulation header). False when the type refuses them, or when
// they exceed its maximum serialized size (Fast DDS never delivers such a sample). Whatever
// the deserializer throws escapes, as it would escape a node's take().
template <class Message>
bool deserialize_as_dds(const std::uint8_t* data, std::size_t size, Message& out) {
  typename dds::TopicTraits<Message>::PubSubType type;
  if (size > type.m_typeSize) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, &out);
}

// A wire target's whole body: the payload as DDS delivers it, then `node_step` (what the node
// that reads Message does with a sample) on what decoded.
template <class Message, class NodeStep>
int fuzz_payload(const std::uint8_t* data, std::size_t size, NodeStep&& node_step) {
  Message message;
  if (deserialize_as_dds(data, size, message)) node_step(message);
  return 0;
}

}  // namespace leanguard::fuzz
