// RoadPosition as risk_estimator takes it: deserialized, converted, checked.
#include "components/risk_estimator/risk_estimator_wire.hpp"
#include "tests/fuzz/wire_fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  return lg::fuzz::fuzz_payload<lg::msg::RoadPosition>(
      data, size, [](const lg::msg::RoadPosition& position) {
        lg::risk_estimator::find_invalid_field(lg::risk_estimator::to_sample(position));
      });
}
