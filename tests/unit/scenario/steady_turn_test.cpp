// The closed loop (virtual rider + full model + CVODE, through run_scenario) settles on circles
// of 30, 60 and 120 m radius at 30-90 km/h to the analytic equilibrium roll within 0.3 deg:
//   paper.yaml: atan(u^2 / (g R));  sport_tourer: MODEL.md section 7 tyre width + wheel spin.
// Domain: kappa u <= 0.33 rad/s, where the closed forms themselves hold to <= 0.27 deg
// (docs/model.md section 5, table); R = 30 m at 50 km/h (0.46 rad/s) is left out for that reason.
// Chest lean: with a commanded chest lean into the turn the roll follows MODEL.md section 3's
// first-order law phi = -u r / g - phi_r Mc lc / A (measured phi_r).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "components/road/road_file.hpp"
#include "components/road/road_yaml.hpp"
#include "sim/model/vehicle_parameters_yaml.hpp"
#include "sim/rider/rider_parameters.hpp"
#include "sim/scenario/batch_run.hpp"

namespace ls = leanguard::scenario;
namespace lm = leanguard::model;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 9.80665;

std::string src(const std::string& p) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + p;
}

ls::Scenario circle(const std::string& vehicle, double radius_m, double speed_kmh) {
  ls::Scenario s = ls::load_scenario(src("config/scenarios/steady_circle_r60.yaml"));
  s.vehicle = lm::load_vehicle_parameters(src("config/vehicles/" + vehicle + ".yaml"));
  const std::string road =
      "config/scenarios/roads/circle_r" + std::to_string(static_cast<int>(radius_m)) + ".yaml";
  s.road =
      std::make_shared<const leanguard::road::Road>(leanguard::road::load_road_file(src(road)));
  const double u = speed_kmh / 3.6;
  s.initial_speed_mps = u;
  s.speed_profile_mps = leanguard::rider::Profile(u);
  const double arc_m = 2.0 * std::numbers::pi * radius_m * 330.0 / 360.0;
  s.duration_s = std::min(30.0, (40.0 + 0.97 * arc_m) / u);
  return s;
}

double settled_roll(const ls::RunResult& r, double* spread) {
  // Mean over the last second, and its spread (shows it has settled).
  double sum = 0.0, lo = 1e9, hi = -1e9;
  int n = 0;
  const double t_end = r.rows.back().t_s;
  for (const auto& row : r.rows) {
    if (row.t_s < t_end - 1.0) continue;
    sum += row.roll_rad;
    lo = std::min(lo, row.roll_rad);
    hi = std::max(hi, row.roll_rad);
    ++n;
  }
  *spread = hi - lo;
  return sum / n;
}

double tyre_width_and_spin_roll(const lm::VehicleParameters& p, double u, double radius_m) {
  const double m = p.total_mass_kg(), hg = p.upright_cog_height_m();
  const double lf = p.front_contact_ahead_m, lr = p.rear_contact_behind_m;
  const double gyro = p.front_tyre.spin_inertia_kgm2 / p.front_tyre.rolling_radius_m +
                      p.rear_tyre.spin_inertia_kgm2 / p.rear_tyre.rolling_radius_m;
  const double t = (p.front_tyre.crown_radius_m * lr + p.rear_tyre.crown_radius_m * lf) / (lf + lr);
  const double theta = std::atan(u * u / radius_m / kG * (1.0 + gyro / (m * hg)));
  return theta + std::asin(t * std::sin(theta) / (hg - t));
}

struct Turn {
  double radius_m, speed_kmh;
};
const Turn kTurns[] = {{30, 30}, {60, 30}, {60, 50}, {60, 70}, {120, 50}, {120, 70}, {120, 90}};

TEST(ClosedLoopSteadyTurn, PaperVehicleSettlesToPointMassRoll) {
  for (const Turn& turn : kTurns) {
    const ls::Scenario sc = circle("paper", turn.radius_m, turn.speed_kmh);
    const ls::RunResult r = ls::run_scenario(sc);
    ASSERT_FALSE(r.first_event) << "unexpected loss-of-control event";
    double spread = 0.0;
    const double roll = -settled_roll(r, &spread);
    const double u = turn.speed_kmh / 3.6;
    const double formula = std::atan(u * u / (kG * turn.radius_m));
    EXPECT_NEAR(roll, formula, 0.3 * kDeg) << "R " << turn.radius_m << " " << turn.speed_kmh;
    EXPECT_LT(spread, 0.05 * kDeg);
    std::cout << "[ paper R " << turn.radius_m << " " << turn.speed_kmh << " km/h: roll "
              << roll / kDeg << " deg, formula " << formula / kDeg << " ]\n";
  }
}

TEST(ClosedLoopSteadyTurn, SportTourerSettlesToTyreWidthAndSpinRoll) {
  for (const Turn& turn : kTurns) {
    const ls::Scenario sc = circle("sport_tourer", turn.radius_m, turn.speed_kmh);
    const ls::RunResult r = ls::run_scenario(sc);
    ASSERT_FALSE(r.first_event) << "unexpected loss-of-control event";
    double spread = 0.0;
    const double roll = -settled_roll(r, &spread);
    const double formula =
        tyre_width_and_spin_roll(sc.vehicle, turn.speed_kmh / 3.6, turn.radius_m);
    EXPECT_NEAR(roll, formula, 0.3 * kDeg) << "R " << turn.radius_m << " " << turn.speed_kmh;
    EXPECT_LT(spread, 0.05 * kDeg);
    std::cout << "[ sport_tourer R " << turn.radius_m << " " << turn.speed_kmh << " km/h: roll "
              << roll / kDeg << " deg, formula " << formula / kDeg << " ]\n";
  }
}

TEST(ClosedLoopSteadyTurn, ChestLeanIntoTheTurnFollowsTheFirstOrderLaw) {
  const double radius = 120.0, kmh = 30.0, u = kmh / 3.6;
  double previous = 1.0;
  for (double chest_deg : {0.0, -5.0, -10.0}) {
    ls::Scenario sc = circle("paper", radius, kmh);
    sc.chest_lean_profile_rad = leanguard::rider::Profile(chest_deg * kDeg);
    const ls::RunResult r = ls::run_scenario(sc);
    ASSERT_FALSE(r.first_event);
    double spread = 0.0;
    const double roll = settled_roll(r, &spread);
    const double chest = r.rows.back().chest_lean_rad;
    const auto& p = sc.vehicle;
    const double a = p.main_body.mass_kg * p.main_body.cog_height_m +
                     p.chest.mass_kg * (p.chest.joint_height_m + p.chest.cog_above_joint_m);
    const double first_order =
        -u * u / radius / kG - chest * p.chest.mass_kg * p.chest.cog_above_joint_m / a;
    EXPECT_NEAR(roll, first_order, 0.3 * kDeg) << "chest " << chest_deg;
    EXPECT_NEAR(chest, chest_deg * kDeg, 0.5 * kDeg);  // PD holds the command
    EXPECT_LT(std::abs(roll), previous);               // leaning in lets the vehicle lean less
    previous = std::abs(roll);
    std::cout << "[ chest " << chest_deg << " deg (held " << chest / kDeg << "): roll "
              << roll / kDeg << " deg, first order " << first_order / kDeg << " ]\n";
  }
}

// Grip: a 60 m circle at 60 km/h needs 0.47 g; on mu 0.4 it ends in a slide or lowside, on
// mu 0.8 the same ride has no event.
TEST(ClosedLoopGrip, CircleBeyondTheRoadsAdhesionEndsInLossOfControl) {
  for (double mu : {0.4, 0.8}) {
    ls::Scenario sc = circle("sport_tourer", 60.0, 60.0);
    const std::string text =
        "name: c\nstart: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\ndefaults: {width_m: 3.5, mu_x: " +
        std::to_string(mu) + ", mu_y: " + std::to_string(mu) +
        "}\nsegments:\n  - {type: line, length_m: 40.0}\n  - {type: arc, radius_m: 60.0, "
        "direction: left, angle_deg: 330.0}\n";
    sc.road = std::make_shared<const leanguard::road::Road>(
        leanguard::road::parse_road_yaml(text, "circle.yaml"));
    const ls::RunResult r = ls::run_scenario(sc);
    if (mu < 0.5) {
      ASSERT_TRUE(r.first_event.has_value());
      const auto kind = r.first_event->kind;
      EXPECT_TRUE(kind == leanguard::integrator::LossOfControlKind::kSlide ||
                  kind == leanguard::integrator::LossOfControlKind::kLowside);
      // Not before the bend: the straight is 40 m long (2.4 s at 60 km/h).
      EXPECT_GT(r.first_event->time_s, 2.0);
      EXPECT_EQ(r.rows.back().event, leanguard::integrator::kind_name(kind));
      std::cout << "[ mu " << mu << ": " << leanguard::integrator::describe(*r.first_event)
                << " ]\n";
    } else {
      EXPECT_FALSE(r.first_event.has_value());
    }
  }
}
}  // namespace
