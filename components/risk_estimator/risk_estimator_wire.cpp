#include "components/risk_estimator/risk_estimator_wire.hpp"

#include "components/wire/wire_fields.hpp"

namespace leanguard::risk_estimator {

StateSample to_sample(const msg::VehicleState& s) {
  auto out = wire::from_message<StateSample>(s);
  out.source_stamp = wire::answer_source_stamp(s);  // the assessment's, copied unchanged
  return out;
}

PositionSample to_sample(const msg::RoadPosition& p) {
  return wire::from_message<PositionSample>(p);
}

void to_input(const msg::RoadHorizon& h, HorizonInput& out) {
  fields::from_wire(fields::kRoadHorizonFields, h, out);
}

void to_message(const Assessment& a, msg::RiskAssessment& out) {
  wire::to_message(a, out);
}

}  // namespace leanguard::risk_estimator
