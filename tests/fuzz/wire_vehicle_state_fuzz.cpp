// VehicleState as road_map and risk_estimator take it: deserialized, converted, checked.
#include "components/risk_estimator/risk_estimator_wire.hpp"
#include "components/road_map/road_map_wire.hpp"
#include "tests/fuzz/wire_fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  return lg::fuzz::fuzz_payload<lg::msg::VehicleState>(
      data, size, [](const lg::msg::VehicleState& state) {
        lg::road_map::find_invalid_field(lg::road_map::to_sample(state));
        lg::risk_estimator::find_invalid_field(lg::risk_estimator::to_sample(state));
      });
}
