#include "sim/integrator/loss_of_control.hpp"

#include <sstream>

namespace leanguard::integrator {

std::string kind_name(LossOfControlKind kind) {
  switch (kind) {
    case LossOfControlKind::kLowside:
      return "lowside";
    case LossOfControlKind::kSlide:
      return "slide";
    case LossOfControlKind::kRoadDeparture:
      return "road_departure";
  }
  return "unknown";
}

std::string describe(const LossOfControlEvent& event) {
  std::ostringstream text;
  text << kind_name(event.kind) << " at t = " << event.time_s << " s";
  switch (event.cause) {
    case SlideCause::kFrontSaturated:
      text << " (front tyre at its friction limit)";
      break;
    case SlideCause::kRearSaturated:
      text << " (rear tyre at its friction limit)";
      break;
    case SlideCause::kRearSlipAngle:
      text << " (rear slip angle beyond the limit)";
      break;
    case SlideCause::kNone:
      break;
  }
  return text.str();
}

LossOfControlMargins loss_of_control_margins(const model::DipState& state,
                                             const model::DipInputs& inputs,
                                             const model::DipEvaluation& evaluation,
                                             const LossOfControlLimits& limits) {
  LossOfControlMargins m;
  const double true_roll_rad = state.roll_rad + inputs.bank_rad;
  m.roll_rad2 = limits.roll_limit_rad * limits.roll_limit_rad - true_roll_rad * true_roll_rad;
  const double alpha_r = evaluation.rear.slip_angle_rad;
  m.rear_slip_rad2 = limits.rear_slip_limit_rad * limits.rear_slip_limit_rad - alpha_r * alpha_r;
  m.front_saturation = evaluation.front.utilization - limits.saturation_utilization;
  m.rear_saturation = evaluation.rear.utilization - limits.saturation_utilization;
  return m;
}

}  // namespace leanguard::integrator
