// RiderCommand as the plant takes it: deserialized, converted, checked.
#include "harness/plant/plant_wire.hpp"
#include "tests/fuzz/wire_fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  lg::msg::RiderCommand command;
  if (!lg::fuzz::deserialize_as_dds(data, size, command))
    return 0;
  lg::plant::invalid_field(lg::plant::to_sample(command));
  return 0;
}
