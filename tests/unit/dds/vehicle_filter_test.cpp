// Sharding by vehicle: the slice's text, and the content filter's reading of vehicle_id from a
// serialized sample. The truth for the filter is the generated type support itself: every
// per-vehicle wire type, serialized by fastddsgen's code with a known vehicle_id, in both byte
// orders (CDR's encapsulation names the order), must give that id back, and the filter must
// pass it exactly when the slice holds it.
#include <gtest/gtest.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastdds/dds/core/LoanableSequence.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "components/common/config/vehicle_slice.hpp"
#include "components/common/dds/topics.hpp"
#include "components/common/dds/vehicle_filter.hpp"

namespace lgd = leanguard::dds;
namespace msg = leanguard::msg;
using leanguard::config::VehicleSlice;

namespace {

VehicleSlice slice(const std::string& text) {
  std::string error;
  const auto s = VehicleSlice::parse(text, error);
  EXPECT_TRUE(s.has_value()) << text << ": " << error;
  return s.value_or(VehicleSlice{});
}

}  // namespace

TEST(VehicleSlice, RangesAndIds) {
  const VehicleSlice s = slice("1-100,200,300-399");
  for (std::uint32_t id : {1u, 50u, 100u, 200u, 300u, 399u}) EXPECT_TRUE(s.contains(id)) << id;
  for (std::uint32_t id : {0u, 101u, 199u, 201u, 299u, 400u, 4294967295u})
    EXPECT_FALSE(s.contains(id)) << id;
  EXPECT_EQ(s.text(), "1-100,200,300-399");
  EXPECT_TRUE(slice("").all());
  EXPECT_TRUE(slice("all").contains(123456));
  EXPECT_EQ(slice("0-4294967295").text(), "0-4294967295");
  EXPECT_TRUE(slice("7-7").contains(7));
  EXPECT_EQ(slice("7-7").text(), "7");
}

// A slice of given ids holds exactly those ids, whatever their order and repeats, and its text
// parses back to the same set.
TEST(VehicleSlice, OfIdsHoldsExactlyThem) {
  const std::vector<std::uint32_t> ids{9, 3, 4, 5, 1, 4, 12, 11, 4294967295u};
  const VehicleSlice s = VehicleSlice::of(ids);
  for (std::uint32_t id = 0; id <= 14; ++id) {
    const bool given = std::find(ids.begin(), ids.end(), id) != ids.end();
    EXPECT_EQ(s.contains(id), given) << id;
  }
  EXPECT_TRUE(s.contains(4294967295u));
  EXPECT_EQ(s.text(), "1,3-5,9,11-12,4294967295");
  EXPECT_EQ(slice(s.text()).ranges(), s.ranges());
  EXPECT_TRUE(VehicleSlice::of({}).all());
}

TEST(VehicleSlice, WhatIsNotASliceSaysWhy) {
  for (const auto& [text, why] :
       std::vector<std::pair<std::string, std::string>>{{"1-", "neither"},
                                                        {"-5", "neither"},
                                                        {"a", "neither"},
                                                        {"1,,2", "neither"},
                                                        {"1,", "neither"},
                                                        {"5-3", "below its start"},
                                                        {"1-10,5", "does not come after"},
                                                        {"3,2", "does not come after"},
                                                        {"4294967296", "neither"},
                                                        {" 1", "neither"}}) {
    std::string error;
    EXPECT_FALSE(VehicleSlice::parse(text, error).has_value()) << text;
    EXPECT_NE(error.find(why), std::string::npos) << text << ": " << error;
  }
}

namespace {

// The payload fastddsgen's code writes for `sample`, in the byte order asked for.
template <class T>
eprosima::fastrtps::rtps::SerializedPayload_t serialized(T& sample, bool little_endian) {
  typename lgd::TopicTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  if (little_endian) {
    EXPECT_TRUE(type.serialize(&sample, &payload));
  } else {
    // The generated serialize() writes the host's order; the other order by hand, as a big-
    // endian peer would: encapsulation, then the members through the same generated code.
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload.data), payload.max_size);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::BIG_ENDIANNESS,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.serialize_encapsulation();
    sample.serialize(cdr);
    payload.length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
  }
  return payload;
}

template <class T>
void expect_vehicle_read(std::uint32_t id) {
  T sample;
  sample.vehicle_id(id);
  auto& factory = lgd::vehicle_slice_filter_factory();
  eprosima::fastdds::dds::IContentFilter* filter = nullptr;
  eprosima::fastdds::dds::LoanableSequence<const char*> no_parameters;
  ASSERT_EQ(factory.create_content_filter(lgd::kVehicleSliceFilterClass, "t", nullptr,
                                          "1-100,305419896", no_parameters, filter),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  for (const bool little : {true, false}) {
    const auto payload = serialized(sample, little);
    EXPECT_EQ(lgd::serialized_vehicle_id(payload), id) << (little ? "LE" : "BE");
    const bool expected = (id >= 1 && id <= 100) || id == 305419896;
    EXPECT_EQ(filter->evaluate(payload, {}, {}), expected) << id << (little ? " LE" : " BE");
  }
  EXPECT_EQ(factory.delete_content_filter(lgd::kVehicleSliceFilterClass, filter),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
}

}  // namespace

TEST(VehicleFilter, ReadsTheVehicleOfEveryPerVehicleType) {
  for (const std::uint32_t id : {1u, 100u, 101u, 305419896u, 4294967295u}) {
    expect_vehicle_read<msg::VehicleState>(id);
    expect_vehicle_read<msg::RoadPosition>(id);
    expect_vehicle_read<msg::RoadHorizon>(id);
    expect_vehicle_read<msg::RiskAssessment>(id);
    expect_vehicle_read<msg::RiderWarning>(id);
    expect_vehicle_read<msg::PlantTruth>(id);
    expect_vehicle_read<msg::RiderCommand>(id);
  }
  static_assert(lgd::PerVehicle<msg::VehicleState>);
  static_assert(!lgd::PerVehicle<msg::ComponentHealth>);
}

TEST(VehicleFilter, PayloadsItCannotReadPassNothing) {
  eprosima::fastrtps::rtps::SerializedPayload_t shorter(8);
  shorter.length = 7;
  EXPECT_FALSE(lgd::serialized_vehicle_id(shorter).has_value());
  eprosima::fastrtps::rtps::SerializedPayload_t parameter_list(16);
  parameter_list.length = 16;
  parameter_list.data[1] = 0x03;  // PL_CDR_LE: not how these types travel
  EXPECT_FALSE(lgd::serialized_vehicle_id(parameter_list).has_value());
  // A bad expression is refused when the filter is made.
  eprosima::fastdds::dds::IContentFilter* filter = nullptr;
  eprosima::fastdds::dds::LoanableSequence<const char*> no_parameters;
  EXPECT_EQ(lgd::vehicle_slice_filter_factory().create_content_filter(
                lgd::kVehicleSliceFilterClass, "t", nullptr, "9-1", no_parameters, filter),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_BAD_PARAMETER);
  EXPECT_EQ(filter, nullptr);
}
