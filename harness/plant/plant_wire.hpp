#pragma once
// The plant node's conversions between the simulation and the wire types, shared with the
// batch runner: the batch feeds the pipeline the very VehicleState the node publishes and
// reacts to a RiderWarning exactly as the node does, so that a lockstep run through the
// processes and the in-process batch run compute the same bits.

#include <cstdint>

#include "harness/plant/plant_core.hpp"
#include "leanguard_idl/Common.h"
#include "leanguard_idl/PlantTruth.h"
#include "leanguard_idl/RiderCommand.h"
#include "leanguard_idl/RiderWarning.h"
#include "leanguard_idl/VehicleState.h"
#include "sim/integrator/loss_of_control.hpp"
#include "sim/scenario/scenario_stepper.hpp"

namespace leanguard::plant {

msg::LossOfControl to_wire(const integrator::LossOfControlEvent& event);

// The stepper's current sample k as vehicle `vehicle_id`'s VehicleState (seq k + 1). `stamp`
// is the state's own source stamp (the node: wall clocks now at t_k); its sim time is t_k.
void to_state_message(const scenario::ScenarioStepper& stepper, std::uint32_t vehicle_id,
                      const msg::Stamp& stamp, msg::VehicleState& state);
// The same sample's PlantTruth (tyre forces, true adhesion, first loss-of-control event).
void to_truth_message(const scenario::ScenarioStepper& stepper, std::uint32_t vehicle_id,
                      const msg::Stamp& stamp, msg::PlantTruth& truth);

// The node applies a warning as PlantRunner's take_inputs() shows (plant_runner.cpp):
// invalid_field(), then the lockstep gate (tracking::LockstepGate::settle), then
// rider_warning() to the stepper.
WarningSample to_sample(const msg::RiderWarning& warning);
CommandSample to_sample(const msg::RiderCommand& command);

}  // namespace leanguard::plant
