// RiderWarning as the plant takes it: deserialized, converted, checked, and an accepted one
// turned into the rider's advice.
#include "harness/plant/plant_wire.hpp"
#include "tests/fuzz/wire_fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  return lg::fuzz::fuzz_payload<lg::msg::RiderWarning>(
      data, size, [](const lg::msg::RiderWarning& warning) {
        const lg::plant::WarningSample sample = lg::plant::to_sample(warning);
        if (lg::plant::invalid_field(sample).empty()) lg::plant::rider_warning(sample);
      });
}
