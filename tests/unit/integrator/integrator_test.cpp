// The CVODE simulator against independent truth: conservation of T + V in free motion, a
// fixed-step RK4 of the same equations, analytic and RK4-located event times, and the
// zero-order hold (results do not depend on the internal step size).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "sim/integrator/cvode_simulator.hpp"
#include "sim/integrator/rk4_simulator.hpp"

namespace lm = leanguard::model;
namespace li = leanguard::integrator;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

lm::VehicleParameters vehicle(const std::string& name) {
  return lm::load_vehicle_parameters(std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/vehicles/" +
                                     name + ".yaml");
}

li::CvodeSettings tight_settings() {
  li::CvodeSettings s;
  s.relative_tolerance = 1e-11;
  s.absolute_tolerances = li::default_absolute_tolerances() * 1e-5;
  return s;
}

// A roll-stabilizing steer law (docs/model.md section 6 form, fixed gains) for the test maneuvers.
lm::DipInputs roll_controller(double t_s, const lm::DipState& s) {
  const double reference_rad = t_s > 0.3 ? -6.0 * kDeg : 0.0;
  lm::DipInputs in;
  in.steer_rad = -0.3 * (s.roll_rad - reference_rad) - 0.05 * s.roll_rate_radps;
  in.rear_longitudinal_force_n = 150.0;
  return in;
}

lm::DipState upright(double speed_mps) {
  lm::DipState s;
  s.speed_mps = speed_mps;
  return s;
}

// Energy: no tyre forces, no rider torque, no resistances, flat road -> T + V is a constant of
// the motion (the frame-rotation terms do no work). From a leaned, yawing, rolling start.
class EnergyConservation : public ::testing::TestWithParam<lm::WheelSpinCoupling> {};

TEST_P(EnergyConservation, TotalEnergyConstantOverFiveSeconds) {
  const lm::DipModel model(vehicle("sport_tourer"), {false, false, GetParam()});
  lm::DipState s;
  s.speed_mps = 6.0;
  s.lateral_speed_mps = 0.4;
  s.yaw_rate_radps = 0.6;
  s.roll_rad = 0.35;
  s.chest_lean_rad = -0.1;
  s.roll_rate_radps = 0.2;
  s.chest_lean_rate_radps = 0.5;
  li::CvodeSimulator sim(model, s, 0.0, tight_settings());
  const double e0 = model.kinetic_energy(s) + model.potential_energy(s, 0.0);
  double worst = 0.0;
  double max_roll = 0.0;
  for (int k = 1; k <= 500; ++k) {
    sim.advance_to(0.01 * k, lm::DipInputs{});
    const lm::DipState& x = sim.state();
    const double e = model.kinetic_energy(x) + model.potential_energy(x, 0.0);
    worst = std::max(worst, std::abs(e - e0) / std::abs(e0));
    max_roll = std::max(max_roll, std::abs(x.roll_rad));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(max_roll, 1.0);  // the motion is far from trivial: the vehicle falls over
  std::cout << "[ worst relative energy drift " << worst << " ]\n";
}

INSTANTIATE_TEST_SUITE_P(Couplings, EnergyConservation,
                         ::testing::Values(lm::WheelSpinCoupling::kAngularMomentumOnly,
                                           lm::WheelSpinCoupling::kLiteralLagrangian));

struct Trajectory {
  std::vector<lm::DipState> samples;
  std::vector<li::LossOfControlEvent> events;
};

template <class Simulator>
Trajectory run(Simulator& sim, double duration_s, double rate_hz,
               const std::function<lm::DipInputs(double, const lm::DipState&)>& controller) {
  Trajectory out;
  const int n = static_cast<int>(std::lround(duration_s * rate_hz));
  for (int k = 0; k < n; ++k) {
    const lm::DipState s = sim.state();
    out.samples.push_back(s);
    sim.advance_to((k + 1) / rate_hz, controller(k / rate_hz, s));
  }
  out.samples.push_back(sim.state());
  return out;
}

double max_roll_difference(const Trajectory& a, const Trajectory& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    worst = std::max(worst, std::abs(a.samples[i].roll_rad - b.samples[i].roll_rad));
    worst = std::max(worst, std::abs(a.samples[i].yaw_rate_radps - b.samples[i].yaw_rate_radps));
  }
  return worst;
}

TEST(CvodeSimulator, AgreesWithRk4OnAClosedLoopManeuver) {
  const lm::DipModel model(vehicle("sport_tourer"));
  li::CvodeSimulator cvode(model, upright(15.0), 0.0, tight_settings());
  li::Rk4Simulator rk4(model, upright(15.0), 0.0, 1e-4);
  const Trajectory a = run(cvode, 2.0, 100.0, roll_controller);
  const Trajectory b = run(rk4, 2.0, 100.0, roll_controller);
  EXPECT_LT(max_roll_difference(a, b), 1e-7);
  EXPECT_NEAR(a.samples.back().x_m, b.samples.back().x_m, 1e-6);
  EXPECT_NEAR(a.samples.back().rear_lateral_force_n, b.samples.back().rear_lateral_force_n, 1e-4);
  // The maneuver does something: a 6 degree left lean was reached.
  EXPECT_LT(a.samples.back().roll_rad, -3.0 * kDeg);
}

TEST(CvodeSimulator, ZeroOrderHoldMakesResultsIndependentOfStepSize) {
  const lm::DipModel model(vehicle("sport_tourer"));
  li::CvodeSettings small_steps = tight_settings();
  small_steps.max_step_s = 3e-5;
  li::CvodeSimulator free_steps(model, upright(15.0), 0.0, tight_settings());
  li::CvodeSimulator forced(model, upright(15.0), 0.0, small_steps);
  const Trajectory a = run(free_steps, 2.0, 100.0, roll_controller);
  const Trajectory b = run(forced, 2.0, 100.0, roll_controller);
  EXPECT_GT(forced.statistics().steps, 2 * free_steps.statistics().steps);
  EXPECT_LT(max_roll_difference(a, b), 1e-8);
  // Default tolerances against the tight run: close enough for plots and scoring.
  li::CvodeSimulator nominal(model, upright(15.0), 0.0);
  const Trajectory c = run(nominal, 2.0, 100.0, roll_controller);
  EXPECT_LT(max_roll_difference(a, c), 1e-4);
}

// Uncontrolled capsize from 2 degrees: CVODE's root against the crossing of |phi| = 70 degrees
// located on a fine RK4 trajectory by cubic Hermite interpolation of (phi, phi_dot).
TEST(CvodeSimulator, CapsizeEventAtTheRk4Crossing) {
  const lm::DipModel model(vehicle("sport_tourer"));
  lm::DipState start = upright(15.0);
  start.roll_rad = 2.0 * kDeg;
  li::CvodeSimulator cvode(model, start, 0.0, tight_settings());
  std::optional<li::LossOfControlEvent> event;
  for (int k = 1; k <= 300 && !event; ++k) event = cvode.advance_to(0.01 * k, {}).event;
  ASSERT_TRUE(event.has_value());
  EXPECT_EQ(event->kind, li::LossOfControlKind::kLowside);
  EXPECT_EQ(li::kind_name(event->kind), "lowside");

  const double h = 1e-4;
  li::Rk4Simulator rk4(model, start, 0.0, h);
  const double limit = 70.0 * kDeg;
  double crossing = -1.0;
  for (int k = 1; k <= 30000; ++k) {
    const lm::DipState a = rk4.state();
    rk4.advance_to(k * h, {});
    const lm::DipState b = rk4.state();
    if (std::abs(b.roll_rad) >= limit) {
      const double sign = b.roll_rad > 0 ? 1.0 : -1.0;
      // Bisection on the Hermite cubic through (phi, phi_dot) at both ends of the step.
      auto phi = [&](double s) {
        const double s2 = s * s, s3 = s2 * s;
        return (2 * s3 - 3 * s2 + 1) * a.roll_rad + (s3 - 2 * s2 + s) * h * a.roll_rate_radps +
               (-2 * s3 + 3 * s2) * b.roll_rad + (s3 - s2) * h * b.roll_rate_radps;
      };
      double lo = 0.0, hi = 1.0;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (sign * phi(mid) >= limit ? hi : lo) = mid;
      }
      crossing = (k - 1 + 0.5 * (lo + hi)) * h;
      break;
    }
  }
  ASSERT_GT(crossing, 0.0);
  EXPECT_NEAR(event->time_s, crossing, 1e-6);
  EXPECT_NEAR(std::abs(cvode.state().roll_rad), limit, 0.02);
}

// Road departure through the caller's margin: upright, straight, no tyre or resistance forces,
// heading 0.1 rad off the road axis from 3 m left of it -> |y| = 3.5 at 0.5 / (u sin 0.1).
TEST(CvodeSimulator, RoadDepartureAtTheAnalyticTime) {
  const lm::DipModel model(vehicle("sport_tourer"), {true, false});
  lm::DipState start = upright(20.0);
  start.y_m = 3.0;
  start.yaw_rad = 0.1;
  const li::RoadMarginFunction margin = [](const lm::DipState& s) { return 3.5 - std::abs(s.y_m); };
  li::CvodeSettings settings = tight_settings();
  settings.stop_at_first_event = true;
  li::CvodeSimulator sim(model, start, 0.0, settings, {}, margin);
  li::AdvanceResult result;
  for (int k = 1; k <= 100 && !result.event; ++k) result = sim.advance_to(0.005 * k, {});
  ASSERT_TRUE(result.event.has_value());
  EXPECT_EQ(result.event->kind, li::LossOfControlKind::kRoadDeparture);
  EXPECT_NEAR(result.event->time_s, 0.5 / (20.0 * std::sin(0.1)), 1e-7);
  EXPECT_EQ(result.time_s, result.event->time_s);  // stopped at the event
  EXPECT_NEAR(sim.state().y_m, 3.5, 1e-6);
}

// Slide: a steer step on a slippery road saturates the front tyre and then swings the rear out.
// The front-saturation slide must come exactly 0.2 s after the front utilization enters the
// band [0.995, ...), and the rear slip-angle slide when |alpha_r| reaches 10 degrees, both
// located on an RK4 trajectory by interpolation between fine steps.
TEST(CvodeSimulator, SlideEventsAtTheRk4LocatedTimes) {
  const lm::DipModel model(vehicle("sport_tourer"));
  lm::DipInputs in;
  in.steer_rad = 0.08;
  in.front_adhesion = {0.3, 0.3};
  in.rear_adhesion = {0.3, 0.3};
  li::CvodeSimulator cvode(model, upright(12.0), 0.0, tight_settings());
  for (int k = 1; k <= 200; ++k) cvode.advance_to(0.005 * k, in);
  std::optional<li::LossOfControlEvent> front_slide, rear_slip;
  for (const auto& e : cvode.events()) {
    if (e.cause == li::SlideCause::kFrontSaturated && !front_slide) front_slide = e;
    if (e.cause == li::SlideCause::kRearSlipAngle && !rear_slip) rear_slip = e;
  }
  ASSERT_TRUE(front_slide.has_value());
  ASSERT_TRUE(rear_slip.has_value());
  // The steer step also throws the vehicle over: the events come in time order, the first one
  // is the one PlantTruth reports.
  ASSERT_TRUE(cvode.first_event().has_value());
  for (std::size_t i = 1; i < cvode.events().size(); ++i) {
    EXPECT_LE(cvode.events()[i - 1].time_s, cvode.events()[i].time_s);
  }

  const double h = 1e-5;
  li::Rk4Simulator rk4(model, upright(12.0), 0.0, h);
  auto front_band = [&](const lm::DipState& s) {
    return model.evaluate(s, in).front.utilization - 0.995;
  };
  auto rear_slip_margin = [&](const lm::DipState& s) {
    return 10.0 * kDeg - std::abs(model.evaluate(s, in).rear.slip_angle_rad);
  };
  double band_prev = front_band(rk4.state()), slip_prev = rear_slip_margin(rk4.state());
  double entry = -1.0, slip_time = -1.0;
  for (int k = 1; k <= 100000 && (entry < 0.0 || slip_time < 0.0); ++k) {
    rk4.advance_to(k * h, in);
    const double band_now = front_band(rk4.state()), slip_now = rear_slip_margin(rk4.state());
    if (entry < 0.0 && band_prev < 0.0 && band_now >= 0.0) {
      entry = (k - 1 + band_prev / (band_prev - band_now)) * h;
    }
    if (slip_time < 0.0 && slip_prev > 0.0 && slip_now <= 0.0) {
      slip_time = (k - 1 + slip_prev / (slip_prev - slip_now)) * h;
    }
    band_prev = band_now;
    slip_prev = slip_now;
  }
  ASSERT_GT(entry, 0.0);
  ASSERT_GT(slip_time, 0.0);
  EXPECT_NEAR(front_slide->time_s, entry + 0.2, 1e-5);
  EXPECT_NEAR(rear_slip->time_s, slip_time, 1e-5);
}

// The same steer step with grip to spare produces no event.
TEST(CvodeSimulator, NoEventWithEnoughGrip) {
  const lm::DipModel model(vehicle("sport_tourer"));
  li::CvodeSimulator cvode(model, upright(12.0), 0.0);
  const auto trajectory = run(cvode, 3.0, 200.0, roll_controller);
  EXPECT_TRUE(cvode.events().empty());
}

TEST(CvodeSimulator, RejectsBadInputsAndKeepsState) {
  const lm::DipModel model(vehicle("sport_tourer"));
  li::CvodeSimulator sim(model, upright(10.0), 0.0);
  lm::DipInputs bad;
  bad.steer_rad = std::nan("");
  EXPECT_THROW(sim.advance_to(0.01, bad), std::invalid_argument);
  sim.advance_to(0.01, {});
  EXPECT_THROW(sim.advance_to(0.005, {}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(sim.time_s(), 0.01);
  EXPECT_TRUE(sim.state().to_vector().allFinite());
  EXPECT_GT(sim.statistics().steps, 0);
}

}  // namespace
