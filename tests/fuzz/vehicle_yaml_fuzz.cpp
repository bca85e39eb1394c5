// Vehicle parameter files (components/vehicle/vehicle_parameters_yaml.hpp).
#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = leanguard::fuzz::text_of(data, size);
  leanguard::fuzz::expect_accepted_or_located(
      text, [&] { leanguard::model::parse_vehicle_parameters(text, "fuzz_vehicle.yaml"); });
  return 0;
}
