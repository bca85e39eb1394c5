// RoadPosition as risk_estimator takes it: deserialized, converted, checked.
#include "components/risk_estimator/risk_estimator_wire.hpp"
#include "tests/fuzz/wire_fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  lg::msg::RoadPosition position;
  if (!lg::fuzz::deserialize_as_dds(data, size, position))
    return 0;
  lg::risk_estimator::find_invalid_field(lg::risk_estimator::to_sample(position));
  return 0;
}
