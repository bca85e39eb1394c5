// The plant node's use of ScenarioStepper (evaluate, publish, feed a NONE warning, advance)
// must leave the trajectory bit for bit that of the stepping contract (scenario_stepper.hpp):
// the rider samples the state at t_k = k / rate, its inputs are held over [t_k, t_k+1], the
// integrator advances to t_k+1, the rider's integrators advance by one period. The reference
// is that contract written out here on the model, rider and integrator directly, not through
// ScenarioStepper or run_scenario, so a change to the stepper's loop cannot hide in both sides.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "harness/plant/plant_core.hpp"
#include "sim/integrator/cvode_simulator.hpp"
#include "sim/integrator/loss_of_control.hpp"
#include "sim/model/dip_model.hpp"
#include "sim/rider/lane_tracking.hpp"
#include "sim/rider/virtual_rider.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_stepper.hpp"

namespace leanguard::plant {
namespace {

const std::string kDir = std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/scenarios/";

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// One sample of the reference loop: what the plant publishes of it.
struct Sample {
  double t_s, x_m, roll_rad, steer_rad;
  std::string event;
};

// The stepping contract on the parts: start on the lane at the scenario's offset and speed in
// the steady turn of the local curvature (the scenario file's documented initial state).
class ReferenceLoop {
 public:
  explicit ReferenceLoop(const scenario::Scenario& sc)
      : sc_(sc),
        model_(sc.vehicle),
        rider_(sc.vehicle, sc.rider, sc.road, sc.speed_profile_mps, sc.chest_lean_profile_rad) {
    rider_.reset({}, sc.initial_s_m);
    const road::CurvePoint lane = rider::lane_point(*sc.road, sc.initial_s_m);
    state_.x_m = lane.x_m - sc.initial_lateral_offset_m * std::sin(lane.heading_rad);
    state_.y_m = lane.y_m + sc.initial_lateral_offset_m * std::cos(lane.heading_rad);
    state_.yaw_rad = lane.heading_rad;
    state_.speed_mps = sc.initial_speed_mps;
    const double ay_mps2 = lane.curvature_1pm * state_.speed_mps * state_.speed_mps;
    state_.yaw_rate_radps = lane.curvature_1pm * state_.speed_mps;
    state_.roll_rad =
        rider_.steady_roll(ay_mps2, 0.0) - rider::surface_at(*sc.road, sc.initial_s_m).bank_rad;
    const rider::VirtualRider* r = &rider_;
    integrator::RoadMarginFunction margin = [r](const model::DipState& s) {
      const rider::LanePosition p = r->locate(s);
      return 0.5 * rider::surface_at(r->road(), p.s_m).width_m - std::abs(p.lateral_offset_m);
    };
    cvode_.emplace(model_, state_, 0.0, scenario::cvode_settings(sc),
                   integrator::LossOfControlLimits{}, margin);
    period_s_ = 1.0 / sc.output_rate_hz;
    last_index_ = static_cast<long>(std::floor(sc.duration_s * sc.output_rate_hz + 1e-9));
    inputs_ = rider_.step(0.0, state_);
  }

  Sample sample() const {
    return {static_cast<double>(k_) * period_s_, state_.x_m, state_.roll_rad, inputs_.steer_rad,
            event_};
  }
  bool done() const { return k_ >= last_index_ || (!event_.empty() && sc_.stop_at_first_event); }
  void advance() {
    const double t_next_s = static_cast<double>(k_ + 1) * period_s_;
    const integrator::AdvanceResult r = cvode_->advance_to(t_next_s, inputs_);
    state_ = cvode_->state();
    event_ = r.event ? integrator::kind_name(r.event->kind) : "";
    if (r.event && !first_event_) first_event_ = r.event;
    rider_.advance(period_s_);
    ++k_;
    inputs_ = rider_.step(t_next_s, state_);
  }
  const std::optional<integrator::LossOfControlEvent>& first_event() const { return first_event_; }

 private:
  const scenario::Scenario& sc_;
  model::DipModel model_;
  rider::VirtualRider rider_;
  std::optional<integrator::CvodeSimulator> cvode_;
  double period_s_ = 0.0;
  long last_index_ = 0;
  long k_ = 0;
  model::DipState state_;
  model::DipInputs inputs_;
  std::string event_;
  std::optional<integrator::LossOfControlEvent> first_event_;
};

TEST(StepperEquivalence, PlantCallPatternEqualsSteppingContract) {
  const scenario::Scenario sc = scenario::load_scenario(kDir + "too_fast_bend.yaml");
  ReferenceLoop reference(sc);
  scenario::ScenarioStepper stepper(sc);
  long k = 0;
  for (;; ++k) {
    (void)stepper.evaluation();
    const wire::TraceRow row = stepper.row();
    const Sample want = reference.sample();
    ASSERT_TRUE(same(row.t_s, want.t_s)) << k;
    ASSERT_TRUE(same(row.x_m, want.x_m)) << "x at sample " << k;
    ASSERT_TRUE(same(row.roll_rad, want.roll_rad)) << "roll at sample " << k;
    ASSERT_TRUE(same(row.steer_rad, want.steer_rad)) << "steer at sample " << k;
    ASSERT_EQ(row.event, want.event) << k;
    ASSERT_EQ(stepper.done(), reference.done()) << k;
    stepper.set_warning(rider_warning(WarningSample{}));
    if (stepper.done()) break;
    stepper.advance();
    reference.advance();
  }
  EXPECT_GT(k, 0);
  // The scenario is too fast for its bend: the ride must end in an event, on both sides.
  ASSERT_TRUE(stepper.first_event().has_value());
  ASSERT_TRUE(reference.first_event().has_value());
  EXPECT_TRUE(same(stepper.first_event()->time_s, reference.first_event()->time_s));
}

// Standstill: an external rider that keeps braking (-3 m/s^2) after the vehicle has stopped.
// A brake is friction: it brings the speed to zero and holds it there, never reversing it, and
// a vehicle held at rest is no loss of control.
TEST(Standstill, BrakingAtRestHoldsTheVehicleWithoutAnEvent) {
  scenario::Scenario sc = scenario::load_scenario(std::string(LEANGUARD_TEST_SOURCE_DIR) +
                                                  "/tests/data/plant_override/ride.yaml");
  sc.initial_speed_mps = 3.0;
  sc.speed_profile_mps = rider::Profile(3.0);
  sc.duration_s = 6.0;
  scenario::ScenarioStepper stepper(sc);
  const rider::RiderParameters& rp = stepper.rider().parameters();
  ExternalRider external(sc.vehicle, rp.chest, rp.speed.front_brake_share, rp.roll.max_steer_rad);
  CommandSample brake;
  brake.vehicle_id = 1;
  brake.override_longitudinal = true;
  brake.longitudinal_accel_mps2 = -3.0;
  brake.valid_for_s = 1.0;
  double lowest = 1e9, x_at_5s = 0.0;
  while (true) {
    external.accept(brake, stepper.time_s());
    stepper.set_inputs(external.apply(stepper.inputs(), stepper.state(), stepper.time_s()));
    lowest = std::min(lowest, stepper.state().speed_mps);
    if (std::abs(stepper.time_s() - 5.0) < 1e-9) x_at_5s = stepper.state().x_m;
    if (stepper.done()) break;
    stepper.advance();
  }
  // 3 m/s at 3 m/s^2: at rest after about 1 s, then held for 5 s.
  EXPECT_GE(lowest, 0.0);
  EXPECT_LT(stepper.state().speed_mps, 1e-6);
  EXPECT_LT(std::abs(stepper.state().x_m - x_at_5s), 1e-6);  // not creeping either way
  EXPECT_FALSE(stepper.first_event().has_value())
      << integrator::kind_name(stepper.first_event()->kind) << " at "
      << stepper.first_event()->time_s;
  EXPECT_NEAR(stepper.time_s(), 6.0, 1e-9);
}

}  // namespace
}  // namespace leanguard::plant
