#pragma once
// The road_map node's conversions between RoadMapCore's value types and the wire types (the
// state and the position through their field tables, components/fields), shared with the batch
// runner: the batch answers each VehicleState with the very RoadPosition and RoadHorizon the
// node publishes, so that the risk estimator sees the same bits in-process as through DDS.
// Generated types only, no DDS runtime.

#include "components/road_map/road_map_core.hpp"
#include "leanguard_idl/RoadHorizon.h"
#include "leanguard_idl/RoadPosition.h"
#include "leanguard_idl/VehicleState.h"

namespace leanguard::road_map {

StateSample to_sample(const msg::VehicleState& state);

// Each answer echoes `state`'s sequence number; its source stamp is the state's publication
// stamp with the state's own simulation time.
void to_message(const PositionResult& position, const msg::VehicleState& state,
                msg::RoadPosition& out);
// Reuses `out`'s sample storage between horizons.
void to_message(const HorizonResult& horizon, const msg::VehicleState& state,
                msg::RoadHorizon& out);
// One grid sample as the wire carries it.
msg::HorizonSample to_message(const road::HorizonSample& sample);

}  // namespace leanguard::road_map
