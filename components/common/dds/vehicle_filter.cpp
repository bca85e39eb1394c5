#include "components/common/dds/vehicle_filter.hpp"

#include <memory>
#include <string>

#include "components/common/config/vehicle_slice.hpp"

namespace leanguard::dds {
namespace {

using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastdds::dds::IContentFilterFactory;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

class VehicleSliceFilter final : public IContentFilter {
 public:
  explicit VehicleSliceFilter(config::VehicleSlice slice) : slice_(std::move(slice)) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                const GUID_t&) const override {
    const std::optional<std::uint32_t> id = serialized_vehicle_id(payload);
    return id && slice_.contains(*id);
  }

 private:
  config::VehicleSlice slice_;
};

class VehicleSliceFilterFactory final : public IContentFilterFactory {
 public:
  ReturnCode create_content_filter(const char*, const char*,
                                   const eprosima::fastdds::dds::TopicDataType*,
                                   const char* filter_expression, const ParameterSeq&,
                                   IContentFilter*& filter_instance) override {
    // A parameter update (no expression) changes nothing: the slice has no parameters.
    if (filter_expression == nullptr) {
      return filter_instance != nullptr ? ReturnCode::RETCODE_OK
                                        : ReturnCode::RETCODE_BAD_PARAMETER;
    }
    std::string error;
    std::optional<config::VehicleSlice> slice =
        config::VehicleSlice::parse(filter_expression, error);
    if (!slice) return ReturnCode::RETCODE_BAD_PARAMETER;
    delete static_cast<VehicleSliceFilter*>(filter_instance);
    filter_instance = new VehicleSliceFilter(std::move(*slice));
    return ReturnCode::RETCODE_OK;
  }
  ReturnCode delete_content_filter(const char*, IContentFilter* filter_instance) override {
    delete static_cast<VehicleSliceFilter*>(filter_instance);
    return ReturnCode::RETCODE_OK;
  }
};

}  // namespace

IContentFilterFactory& vehicle_slice_filter_factory() {
  static VehicleSliceFilterFactory factory;
  return factory;
}

std::optional<std::uint32_t> serialized_vehicle_id(
    const eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  // Encapsulation: 0x00 0x00 plain CDR big-endian, 0x00 0x01 little-endian.
  if (payload.data == nullptr || payload.length < 8 || payload.data[0] != 0x00 ||
      payload.data[1] > 0x01) {
    return std::nullopt;
  }
  const unsigned char* b = payload.data + 4;
  if (payload.data[1] == 0x01) {
    return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
           static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
  }
  return static_cast<std::uint32_t>(b[3]) | static_cast<std::uint32_t>(b[2]) << 8 |
         static_cast<std::uint32_t>(b[1]) << 16 | static_cast<std::uint32_t>(b[0]) << 24;
}

}  // namespace leanguard::dds
