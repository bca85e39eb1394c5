#pragma once
// Where the vehicle is on the TRUE road's driving lane, as a smooth function of its pose (the
// rider's and the plant's view; the map-matching component is the estimator's view). A local
// Newton projection from a guess of s: pure, deterministic and differentiable, so the
// closed loop can be linearized through it. Beyond the road's ends the lane continues straight
// along its end tangent, so a ride that overruns the road still has a lane frame.

#include "components/road/curve_point.hpp"
#include "components/road/road.hpp"
#include "components/vehicle/vehicle_parameters.hpp"
#include "sim/model/dip_inputs.hpp"

namespace leanguard::rider {

struct LanePosition {
  double s_m = 0.0;               // reference arc length of the foot point (may be < 0 or > length)
  double lateral_offset_m = 0.0;  // from the lane centre, > 0 left
  double heading_error_rad = 0.0;  // vehicle yaw minus lane heading, (-pi, pi]
  road::CurvePoint lane;           // lane centre at s (straight extension outside the road)
};

// The lane centre at reference s, extended straight beyond [0, length].
road::CurvePoint lane_point(const road::Road& road, double s_m);
// Road properties at s, clamped to the road's ends.
road::RoadSurface surface_at(const road::Road& road, double s_m);

// Foot point of (x, y) on the lane, searched by Newton from s_guess_m (converges for guesses
// within a fraction of the local radius; the callers pass the last sample's s).
LanePosition locate_on_lane(const road::Road& road, double x_m, double y_m, double yaw_rad,
                            double s_guess_m);

// What the plant takes from the road at the vehicle: bank and grade at O, the true adhesion at
// each contact patch (front Lf ahead of O, rear Lr behind). Steer, forces and rider torque zero.
model::DipInputs road_contact_inputs(const road::Road& road,
                                     const model::VehicleParameters& vehicle, double s_m);

}  // namespace leanguard::rider
