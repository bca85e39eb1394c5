// RoadHorizon as risk_estimator takes it: deserialized, converted into reused storage, checked.
#include "components/risk_estimator/risk_estimator_wire.hpp"
#include "tests/fuzz/wire_fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace lg = leanguard;
  lg::msg::RoadHorizon horizon;
  if (!lg::fuzz::deserialize_as_dds(data, size, horizon))
    return 0;
  static lg::risk_estimator::HorizonInput input;  // reused, as the node reuses it
  lg::risk_estimator::to_input(horizon, input);
  lg::risk_estimator::find_invalid_field(input);
  return 0;
}
