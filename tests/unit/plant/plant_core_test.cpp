// The plant node's pure logic: bus-sample validation, warning levels, the external rider's
// overrides (channels, freshness, limits; expected values from the rider's own formulas),
// the lockstep gate and the absolute-deadline schedule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "harness/plant/plant_core.hpp"
#include "sim/rider/rider_parameters.hpp"

namespace leanguard::plant {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const std::string kConfig = std::string(LEANGUARD_TEST_SOURCE_DIR) + "/config/";

TEST(WarningValidation, AcceptsEveryLevelAndRejectsNonFiniteOrImpossible) {
  WarningSample w;
  for (int level = 0; level <= 4; ++level) {
    w.level = static_cast<fields::WarningLevel>(level);
    EXPECT_EQ(invalid_field(w), "") << level;
  }
  w.level = static_cast<fields::WarningLevel>(5);
  EXPECT_NE(invalid_field(w).find("level"), std::string::npos);
  w.level = static_cast<fields::WarningLevel>(-1);
  EXPECT_NE(invalid_field(w).find("level"), std::string::npos);
  w = {};
  w.recommended_speed_mps = kNaN;
  EXPECT_NE(invalid_field(w).find("recommended_speed_mps"), std::string::npos);
  w = {};
  w.recommended_speed_mps = 200.0;
  EXPECT_NE(invalid_field(w).find("recommended_speed_mps"), std::string::npos);
  // The risk estimator's "no limit found" (its 120 m/s search bound) is advice, not bad input:
  // dropping it stalled every lockstep run on a straight.
  w = {};
  w.recommended_speed_mps = 120.0;
  EXPECT_EQ(invalid_field(w), "");
  w = {};
  w.binding_distance_m = -1.0;
  EXPECT_NE(invalid_field(w).find("binding_distance_m"), std::string::npos);
  w = {};
  w.time_to_binding_s = kInf;
  EXPECT_NE(invalid_field(w).find("time_to_binding_s"), std::string::npos);
  w = {};
  w.level_since_s = -kInf;
  EXPECT_NE(invalid_field(w).find("level_since_s"), std::string::npos);
}

TEST(CommandValidation, RejectsNonFiniteOutOfRangeAndNonPositiveValidity) {
  CommandSample c;
  c.valid_for_s = 0.5;
  EXPECT_EQ(invalid_field(c), "");
  CommandSample bad = c;
  bad.steer_rad = kNaN;
  EXPECT_NE(invalid_field(bad).find("steer_rad"), std::string::npos);
  bad = c;
  bad.steer_rad = 1.5;
  EXPECT_NE(invalid_field(bad).find("steer_rad"), std::string::npos);
  bad = c;
  bad.longitudinal_accel_mps2 = -kInf;
  EXPECT_NE(invalid_field(bad).find("longitudinal_accel_mps2"), std::string::npos);
  bad = c;
  bad.chest_lean_cmd_rad = 1.0;
  EXPECT_NE(invalid_field(bad).find("chest_lean_cmd_rad"), std::string::npos);
  bad = c;
  bad.valid_for_s = 0.0;
  EXPECT_NE(invalid_field(bad).find("valid_for_s"), std::string::npos);
  bad = c;
  bad.valid_for_s = 11.0;
  EXPECT_NE(invalid_field(bad).find("valid_for_s"), std::string::npos);
}

TEST(RiderLevel, UnavailableIsNoWarning) {
  EXPECT_EQ(rider_level(0), rider::WarningLevel::kNone);
  EXPECT_EQ(rider_level(1), rider::WarningLevel::kLow);
  EXPECT_EQ(rider_level(2), rider::WarningLevel::kMedium);
  EXPECT_EQ(rider_level(3), rider::WarningLevel::kStrong);
  EXPECT_EQ(rider_level(4), rider::WarningLevel::kNone);
}

class ExternalRiderTest : public ::testing::Test {
 protected:
  ExternalRiderTest()
      : vehicle_(model::load_vehicle_parameters(kConfig + "vehicles/sport_tourer.yaml")),
        external_(vehicle_, chest_, 0.7, 0.6) {
    inputs_.steer_rad = 0.01;
    inputs_.front_longitudinal_force_n = 11.0;
    inputs_.rear_longitudinal_force_n = 22.0;
    inputs_.rider_torque_nm = 3.0;
    state_.speed_mps = 20.0;
    state_.chest_lean_rad = 0.05;
    state_.chest_lean_rate_radps = 0.2;
  }
  model::VehicleParameters vehicle_;
  rider::ChestControlParameters chest_;
  ExternalRider external_;
  model::DipInputs inputs_;
  model::DipState state_;
};

TEST_F(ExternalRiderTest, NoCommandChangesNothing) {
  EXPECT_FALSE(external_.fresh(0.0));
  const model::DipInputs out = external_.apply(inputs_, state_, 0.0);
  EXPECT_EQ(out.steer_rad, inputs_.steer_rad);
  EXPECT_EQ(out.rider_torque_nm, inputs_.rider_torque_nm);
}

TEST_F(ExternalRiderTest, OnlyFlaggedChannelsAreOverriddenWhileFresh) {
  CommandSample c;
  c.override_steer = true;
  c.steer_rad = -0.05;
  c.valid_for_s = 0.2;
  external_.accept(c, 1.0);
  model::DipInputs out = external_.apply(inputs_, state_, 1.1);
  EXPECT_EQ(out.steer_rad, -0.05);
  EXPECT_EQ(out.front_longitudinal_force_n, 11.0);
  EXPECT_EQ(out.rear_longitudinal_force_n, 22.0);
  EXPECT_EQ(out.rider_torque_nm, 3.0);
  EXPECT_TRUE(external_.fresh(1.2));
  // Stale after valid_for_s: the virtual rider is back.
  EXPECT_FALSE(external_.fresh(1.2001));
  out = external_.apply(inputs_, state_, 1.25);
  EXPECT_EQ(out.steer_rad, 0.01);
}

TEST_F(ExternalRiderTest, HeldChannelsAreTheFreshOverridesOnly) {
  EXPECT_FALSE(external_.held_channels(0.0).speed);
  CommandSample c;
  c.override_longitudinal = true;
  c.override_chest = true;  // the chest has no integrator to hold
  c.valid_for_s = 0.2;
  external_.accept(c, 1.0);
  rider::IntegratorHold hold = external_.held_channels(1.1);
  EXPECT_TRUE(hold.speed);
  EXPECT_FALSE(hold.path);
  hold = external_.held_channels(1.2001);  // stale: the virtual rider integrates again
  EXPECT_FALSE(hold.speed);
  c.override_longitudinal = false;
  c.override_steer = true;
  external_.accept(c, 2.0);
  hold = external_.held_channels(2.0);
  EXPECT_FALSE(hold.speed);
  EXPECT_TRUE(hold.path);
}

TEST_F(ExternalRiderTest, SteerLimitedToTheRidersSaturation) {
  CommandSample c;
  c.override_steer = true;
  c.steer_rad = 0.9;
  c.valid_for_s = 1.0;
  external_.accept(c, 0.0);
  EXPECT_EQ(external_.apply(inputs_, state_, 0.0).steer_rad, 0.6);
}

TEST_F(ExternalRiderTest, LongitudinalOverrideIsForceForTheDemandOnLevelRoad) {
  CommandSample c;
  c.override_longitudinal = true;
  c.longitudinal_accel_mps2 = -3.0;
  c.valid_for_s = 1.0;
  external_.accept(c, 0.0);
  const model::DipInputs out = external_.apply(inputs_, state_, 0.0);
  // Hand-computed: M_eff a + drag + rolling resistance at 20 m/s on a level road.
  const auto& f = vehicle_.front_tyre;
  const auto& r = vehicle_.rear_tyre;
  const double m = vehicle_.total_mass_kg();
  const double m_eff = m + f.spin_inertia_kgm2 / (f.rolling_radius_m * f.rolling_radius_m) +
                       r.spin_inertia_kgm2 / (r.rolling_radius_m * r.rolling_radius_m);
  const auto& res = vehicle_.resistance;
  const double total = m_eff * -3.0 + 0.5 * res.air_density_kgpm3 * res.drag_area_m2 * 400.0 +
                       res.rolling_resistance_coeff * m * 9.80665 * std::tanh(40.0);
  ASSERT_LT(total, 0.0);  // braking: shared 70/30
  EXPECT_NEAR(out.front_longitudinal_force_n, 0.7 * total, 1e-9 * std::abs(total));
  EXPECT_NEAR(out.rear_longitudinal_force_n, 0.3 * total, 1e-9 * std::abs(total));
  EXPECT_EQ(out.steer_rad, inputs_.steer_rad);
}

TEST_F(ExternalRiderTest, ChestOverrideIsTheRidersPdToTheCommand) {
  CommandSample c;
  c.override_chest = true;
  c.chest_lean_cmd_rad = 0.15;
  c.valid_for_s = 1.0;
  external_.accept(c, 0.0);
  const model::DipInputs out = external_.apply(inputs_, state_, 0.0);
  const double expected = -chest_.stiffness_nmprad * (0.05 - 0.15) - chest_.damping_nmsprad * 0.2;
  EXPECT_DOUBLE_EQ(out.rider_torque_nm, expected);
  // Far from the command: limited to the rider's strength.
  c.chest_lean_cmd_rad = 0.78;
  external_.accept(c, 0.0);
  state_.chest_lean_rad = -0.5;
  EXPECT_EQ(external_.apply(inputs_, state_, 0.0).rider_torque_nm, chest_.max_torque_nm);
}

TEST(DeadlineSchedule, AbsoluteDeadlinesLatenessAndOverruns) {
  const DeadlineSchedule s(1'000'000, 5'000'000);  // 200 Hz from t = 1 ms
  EXPECT_EQ(s.deadline_ns(0), 1'000'000);
  EXPECT_EQ(s.deadline_ns(1000), 1'000'000 + 1000LL * 5'000'000);
  EXPECT_DOUBLE_EQ(s.lateness_us(2, 11'000'000 + 37'000), 37.0);
  EXPECT_DOUBLE_EQ(s.lateness_us(2, 10'000'000), 0.0);  // early (never): clamps
  EXPECT_FALSE(s.overrun(2, 11'000'000 + 4'999'999));
  EXPECT_TRUE(s.overrun(2, 16'000'000));
  // The next sample is computed midway between two publications.
  for (long k : {0L, 1L, 999L}) {
    EXPECT_EQ(2 * s.step_ns(k), s.deadline_ns(k) + s.deadline_ns(k + 1));
  }
}

}  // namespace
}  // namespace leanguard::plant
