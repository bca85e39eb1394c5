// RoadHorizon as risk_estimator takes it: deserialized, converted into reused storage, checked.
#include "components/risk_estimator/risk_estimator_wire.hpp"
#include "tests/fuzz/wire_fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  return lg::fuzz::fuzz_payload<lg::msg::RoadHorizon>(
      data, size, [](const lg::msg::RoadHorizon& horizon) {
        static lg::risk_estimator::HorizonInput input;  // reused, as the node reuses it
        lg::risk_estimator::to_input(horizon, input);
        lg::risk_estimator::find_invalid_field(input);
      });
}
