#pragma once
// Sharding by vehicle: a content filter on the vehicle_id of the per-vehicle topics. A process
// given a vehicle slice (serve_vehicles, --serve-vehicles) reads those topics through a
// ContentFilteredTopic of this filter class, whose expression is the slice's text. Every
// LeanGuard participant registers the class, so a writer can filter for its readers before it
// sends. The filter reads only the sample's first member: every per-vehicle wire type starts
// with `@key unsigned long vehicle_id` (idl/), which plain CDR puts right after the 4-byte
// encapsulation header, in the byte order that header names. No sample is deserialized.

#include <fastdds/dds/topic/IContentFilterFactory.hpp>

#include <cstdint>
#include <optional>

namespace leanguard::dds {

inline constexpr const char* kVehicleSliceFilterClass = "LEANGUARD_VEHICLE_SLICE";

// The one factory every participant registers (it owns nothing but the filters it made).
eprosima::fastdds::dds::IContentFilterFactory& vehicle_slice_filter_factory();

// The vehicle_id of a serialized per-vehicle sample; nothing for a payload too short to hold it
// or in an encapsulation other than plain CDR.
std::optional<std::uint32_t> serialized_vehicle_id(
    const eprosima::fastrtps::rtps::SerializedPayload_t& payload);

// The types the filter applies to: those with a vehicle_id.
template <class T>
concept PerVehicle = requires(const T& sample) {
  sample.vehicle_id();
};

}  // namespace leanguard::dds
