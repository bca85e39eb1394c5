// The closed loop (virtual rider + full model + CVODE, through run_scenario) settles on circles
// of 30, 60 and 120 m radius at 30-90 km/h to the equilibrium roll within 0.3 deg. Truth: the
// full model's own steady turn at the settled speed, path radius and chest lean, solved by
// Newton's method on the state derivatives (tests/unit/model/steady_turn_equilibrium.hpp),
// which shares nothing with the rider. The grid is every 10 km/h where the road's grip allows:
// a steady demand u^2 / R within 60 % of the mu 1.2 road's adhesion, the range where the tyre
// saturation is within 1 % of linear (docs/model.md section 4) and the circle's entry (a curvature
// step) has room for its transient. Beyond it R = 60 m at 80 km/h (0.84 g) slides the front
// tyre in the step entry.
// docs/model.md's closed forms are checked as well where they hold (kappa u <= 0.3 rad/s,
// docs/model.md section 7.2):  paper.yaml: atan(u^2 / (g R));  sport_tourer: section 7 tyre
// width + wheel spin. Beyond that their error is printed (docs/model.md section 7.2 has the table).
// Chest lean: with a commanded chest lean into the turn the roll follows docs/model.md section 3's
// first-order law phi = -u r / g - phi_r Mc lc / A (measured phi_r) and the exact equilibrium.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "components/road/road_file.hpp"
#include "components/road/road_yaml.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "harness/batch/batch_run.hpp"
#include "sim/model/dip_model.hpp"
#include "sim/rider/rider_parameters.hpp"
#include "tests/unit/model/steady_turn_equilibrium.hpp"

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
  // End 1 s before the arc does: the rider's preview (0.5 s ahead) must not see its end.
  const double arc_m = 2.0 * std::numbers::pi * radius_m * 330.0 / 360.0;
  s.duration_s = std::min(30.0, (40.0 + arc_m) / u - 1.0);
  return s;
}

// Means over the last second of a run, and the roll's spread (shows it has settled).
struct Settled {
  double roll_rad = 0.0, roll_spread_rad = 0.0, speed_mps = 0.0, offset_m = 0.0, chest_rad = 0.0;
};

Settled settled(const ls::RunResult& r) {
  Settled m;
  double lo = 1e9, hi = -1e9;
  int n = 0;
  const double t_end = r.rows.back().t_s;
  for (const auto& row : r.rows) {
    if (row.t_s < t_end - 1.0) continue;
    m.roll_rad += row.roll_rad;
    m.speed_mps += row.speed_mps;
    m.offset_m += row.lateral_offset_m;
    m.chest_rad += row.chest_lean_rad;
    lo = std::min(lo, row.roll_rad);
    hi = std::max(hi, row.roll_rad);
    ++n;
  }
  m.roll_rad /= n;
  m.speed_mps /= n;
  m.offset_m /= n;
  m.chest_rad /= n;
  m.roll_spread_rad = hi - lo;
  return m;
}

// The model's steady turn where the closed loop settled: its speed, O's path radius (the lane
// radius less the leftward offset, left circle) and its chest lean, held by Mrider.
lm::test::SteadyTurnEquilibrium exact_turn(const lm::VehicleParameters& p, double radius_m,
                                           const Settled& m) {
  const lm::DipModel model(p);
  return lm::test::steady_turn_equilibrium(model, m.speed_mps, radius_m - m.offset_m, false,
                                           m.chest_rad);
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

double point_mass_roll(const lm::VehicleParameters&, double u, double radius_m) {
  return std::atan(u * u / (kG * radius_m));
}

struct Turn {
  double radius_m, speed_kmh;
};
constexpr double kRoadMu = 1.2;  // config/scenarios/roads/circle_r*.yaml

// Every 10 km/h from 30 to 90 km/h on 30, 60 and 120 m, where the grip allows (see above).
std::vector<Turn> grid() {
  std::vector<Turn> turns;
  for (double radius : {30.0, 60.0, 120.0}) {
    for (double kmh = 30.0; kmh <= 90.0; kmh += 10.0) {
      const double u = kmh / 3.6;
      if (u * u / radius <= 0.6 * kRoadMu * kG) turns.push_back({radius, kmh});
    }
  }
  return turns;
}

// Closed loop vs the exact equilibrium everywhere; vs the closed form where it holds.
void check_turns(const std::string& vehicle,
                 double (*formula)(const lm::VehicleParameters&, double, double)) {
  double worst_exact = 0.0;
  const std::vector<Turn> turns = grid();
  ASSERT_EQ(turns.size(), 15u);  // R 30: 30-50, R 60: 30-70, R 120: 30-90 km/h
  for (const Turn& turn : turns) {
    const ls::Scenario sc = circle(vehicle, turn.radius_m, turn.speed_kmh);
    const ls::RunResult r = ls::run_scenario(sc);
    ASSERT_FALSE(r.first_event) << "unexpected loss-of-control event R " << turn.radius_m << " "
                                << turn.speed_kmh;
    const Settled m = settled(r);
    EXPECT_LT(m.roll_spread_rad, 0.05 * kDeg) << "R " << turn.radius_m << " " << turn.speed_kmh;
    const auto exact = exact_turn(sc.vehicle, turn.radius_m, m);
    ASSERT_LT(exact.residual, 1e-9) << "R " << turn.radius_m << " " << turn.speed_kmh;
    const lm::DipEvaluation at = lm::DipModel(sc.vehicle).evaluate(exact.state, exact.inputs);
    EXPECT_LE(std::max(at.front.utilization, at.rear.utilization), 0.6)
        << "R " << turn.radius_m << " " << turn.speed_kmh << " is beyond the grid's grip rule";
    const double roll = -m.roll_rad;  // left turn: negative roll
    EXPECT_NEAR(roll, -exact.state.roll_rad, 0.3 * kDeg)
        << "R " << turn.radius_m << " " << turn.speed_kmh;
    worst_exact = std::max(worst_exact, std::abs(roll + exact.state.roll_rad));
    const double u = turn.speed_kmh / 3.6;
    const double closed_form = formula(sc.vehicle, u, turn.radius_m);
    const bool formula_holds = u / turn.radius_m <= 0.3;
    if (formula_holds) {
      EXPECT_NEAR(roll, closed_form, 0.3 * kDeg) << "R " << turn.radius_m << " " << turn.speed_kmh;
    }
    std::cout << "[ " << vehicle << " R " << turn.radius_m << " " << turn.speed_kmh
              << " km/h: roll " << roll / kDeg << " deg, exact " << -exact.state.roll_rad / kDeg
              << " (util " << std::max(at.front.utilization, at.rear.utilization)
              << "), closed form " << closed_form / kDeg
              << (formula_holds ? "" : " (outside its domain, not asserted)") << " ]\n";
  }
  std::cout << "[ " << vehicle << ": largest |closed loop - exact| " << worst_exact / kDeg
            << " deg ]\n";
}

TEST(ClosedLoopSteadyTurn, PaperVehicleSettlesToTheExactAndPointMassRoll) {
  check_turns("paper", point_mass_roll);
}

TEST(ClosedLoopSteadyTurn, SportTourerSettlesToTheExactAndTyreWidthAndSpinRoll) {
  check_turns("sport_tourer", tyre_width_and_spin_roll);
}

TEST(ClosedLoopSteadyTurn, ChestLeanIntoTheTurnFollowsTheFirstOrderLaw) {
  const double radius = 120.0, kmh = 30.0, u = kmh / 3.6;
  double previous = 1.0;
  for (double chest_deg : {0.0, -5.0, -10.0}) {
    ls::Scenario sc = circle("paper", radius, kmh);
    sc.chest_lean_profile_rad = leanguard::rider::Profile(chest_deg * kDeg);
    const ls::RunResult r = ls::run_scenario(sc);
    ASSERT_FALSE(r.first_event);
    const Settled m = settled(r);
    const double roll = m.roll_rad;
    const double chest = m.chest_rad;
    const auto& p = sc.vehicle;
    const double a = p.main_body.mass_kg * p.main_body.cog_height_m +
                     p.chest.mass_kg * (p.chest.joint_height_m + p.chest.cog_above_joint_m);
    const double first_order =
        -u * u / radius / kG - chest * p.chest.mass_kg * p.chest.cog_above_joint_m / a;
    const auto exact = exact_turn(p, radius, m);
    ASSERT_LT(exact.residual, 1e-9);
    EXPECT_NEAR(roll, first_order, 0.3 * kDeg) << "chest " << chest_deg;
    EXPECT_NEAR(roll, exact.state.roll_rad, 0.3 * kDeg) << "chest " << chest_deg;
    EXPECT_NEAR(chest, chest_deg * kDeg, 0.5 * kDeg);  // PD holds the command
    EXPECT_LT(std::abs(roll), previous);               // leaning in lets the vehicle lean less
    previous = std::abs(roll);
    std::cout << "[ chest " << chest_deg << " deg (held " << chest / kDeg << "): roll "
              << roll / kDeg << " deg, first order " << first_order / kDeg << ", exact "
              << exact.state.roll_rad / kDeg << " ]\n";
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
