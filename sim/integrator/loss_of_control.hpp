#pragma once
// Loss-of-control events of docs/model.md section 5 (plant ground truth, for scoring warnings) and
// their continuous root functions. Each "margin" is positive while safe and crosses zero
// downward at the event, so a root finder can place the event in time.

#include <optional>
#include <string>

#include "sim/model/dip_model.hpp"

namespace leanguard::integrator {

enum class LossOfControlKind {
  kLowside,        // |phi + phi_d| beyond the roll limit: capsize or lowside
  kSlide,          // a tyre held at its friction limit, or the rear slip angle too large
  kRoadDeparture,  // |lateral offset| beyond half the road width
};

enum class SlideCause { kNone, kFrontSaturated, kRearSaturated, kRearSlipAngle };

struct LossOfControlEvent {
  LossOfControlKind kind = LossOfControlKind::kLowside;
  SlideCause cause = SlideCause::kNone;
  double time_s = 0.0;
};

// "lowside", "slide", "road_departure": the names the traces and PlantTruth use.
std::string kind_name(LossOfControlKind kind);
std::string describe(const LossOfControlEvent& event);

struct LossOfControlLimits {
  double roll_limit_rad = 70.0 * 3.14159265358979323846 / 180.0;       // true lean |phi + phi_d|
  double rear_slip_limit_rad = 10.0 * 3.14159265358979323846 / 180.0;  // |alpha_r|
  double saturation_utilization = 0.995;                               // "at >= 99.5 % of cap"
  double saturation_duration_s = 0.2;                                  // ... for longer than this
};

// Continuous margins of one state: positive while safe. Squared forms keep them smooth through
// zero roll and zero slip.
struct LossOfControlMargins {
  double roll_rad2 = 0.0;         // limit^2 - (phi + phi_d)^2
  double rear_slip_rad2 = 0.0;    // limit^2 - alpha_r^2
  double front_saturation = 0.0;  // utilization_f - 0.995 (sign shows whether in the band)
  double rear_saturation = 0.0;
};

LossOfControlMargins loss_of_control_margins(const model::DipState& state,
                                             const model::DipInputs& inputs,
                                             const model::DipEvaluation& evaluation,
                                             const LossOfControlLimits& limits);

}  // namespace leanguard::integrator
