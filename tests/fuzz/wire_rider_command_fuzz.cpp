// RiderCommand as the plant takes it: deserialized, converted, checked.
#include "harness/plant/plant_wire.hpp"
#include "tests/fuzz/wire_fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  return lg::fuzz::fuzz_payload<lg::msg::RiderCommand>(
      data, size, [](const lg::msg::RiderCommand& command) {
        lg::plant::invalid_field(lg::plant::to_sample(command));
      });
}
