#pragma once
// What every fuzz target holds the code under test to (docs/testing.md, "Fuzzing"). A file
// loader either accepts its input or refuses it with a config::ConfigError that names the file
// and a line and says what is wrong (docs/system.md, "Configuration and bad input"); any other
// exception, a crash, a sanitizer report, a hang or unbounded memory is a finding. A wire
// sample is deserialized as Fast DDS does, then converted and checked as the node that reads it
// does: accepted or dropped (a counter), never anything else.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "components/common/config/config_error.hpp"

namespace leanguard::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// Runs `load`; the only acceptable failure is a located ConfigError.
template <class Load>
void expect_accepted_or_located(Load&& load) {
  try {
    load();
  } catch (const config::ConfigError& e) {
    if (e.file().empty()) finding(std::string("refusal names no file: ") + e.what());
    if (e.line() < 1) finding(std::string("refusal names no line: ") + e.what());
    if (e.reason().empty()) finding(std::string("refusal gives no reason: ") + e.what());
  } catch (const std::exception& e) {
    finding(std::string("a loader threw something other than ConfigError: ") + e.what());
  }
}

// The bytes as a DDS reader hands them to the type's deserializer (encapsulation header
// included). False when the type refuses them, or when they exceed the type's maximum
// serialized size (Fast DDS never delivers such a sample). Anything the deserializer throws
// is left to propagate: a DDS reader would let it through to the node too.
template <class PubSubType, class Message>
bool deserialize_as_dds(const std::uint8_t* data, std::size_t size, Message& out) {
  PubSubType type;
  if (size > type.m_typeSize) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, &out);
}

}  // namespace leanguard::fuzz
