#pragma once
// The risk_estimator node's conversions between RiskEstimatorCore's value types and the wire
// types (through the types' field tables, components/fields), shared with the batch runner: the
// batch assesses the very VehicleState, RoadPosition and RoadHorizon the nodes publish and
// builds the very RiskAssessment the node publishes, so that the trace's risk columns are the
// same bits in-process as through DDS. Generated types only, no DDS runtime.

#include "components/risk_estimator/risk_estimator_core.hpp"
#include "leanguard_idl/RiskAssessment.h"
#include "leanguard_idl/RoadHorizon.h"
#include "leanguard_idl/RoadPosition.h"
#include "leanguard_idl/VehicleState.h"

namespace leanguard::risk_estimator {

// The state's publication stamp, with the simulation time the state itself carries, becomes
// the assessment's source stamp.
StateSample to_sample(const msg::VehicleState& state);
PositionSample to_sample(const msg::RoadPosition& position);
// Reuses `out`'s sample storage between horizons.
void to_input(const msg::RoadHorizon& horizon, HorizonInput& out);
void to_message(const Assessment& assessment, msg::RiskAssessment& out);

}  // namespace leanguard::risk_estimator
