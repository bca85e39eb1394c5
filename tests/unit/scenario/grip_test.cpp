// Grip: a ride that asks more lateral adhesion than the road gives ends in a slide
// at the moment an independent prediction says; the same ride with enough grip has no event.
// The predictions are closed forms written here from docs/model.md sections 4-5 (quasi-static
// Newton's laws on the whole vehicle, friction ellipse, the slide detector's definition), not
// the code's numbers:
//   1. a wet patch (mu_y steps down) inside a steady bend: each tyre enters the detector's band
//      when its contact reaches the patch, and the slide comes the detector's 0.2 s after the
//      entry of the tyre that stayed there, within the output period and the lane's s-rate error;
//   2. a slow speed ramp on a circle: the slide comes where the quasi-static utilization of the
//      limiting tyre (front or rear, as the closed form says) reaches its cap.
// Slide detector (docs/model.md section 5): a tyre at >= 99.5 % of its cap for more than 0.2 s. The
// smooth saturation y = x / (1 + x^8)^(1/8) (x = Fy_lin / cap, docs/model.md section 4) gives >=
// 0.995 only for x >= 1.50: a tyre whose linear force asks 1.5 times its cap stays in the band.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "components/road/road_yaml.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"
#include "harness/batch/batch_run.hpp"
#include "sim/scenario/scenario_stepper.hpp"

namespace ls = leanguard::scenario;
namespace lm = leanguard::model;
namespace li = leanguard::integrator;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 9.80665;
constexpr double kStraight_m = 40.0;
constexpr double kArc_deg = 340.0;
constexpr double kRampArc_deg = 2000.0;  // several laps: a slow ramp rides far
constexpr double kBandUtilization = 0.995;
constexpr double kBandDuration_s = 0.2;

std::string src(const std::string& p) {
  return std::string(LEANGUARD_TEST_SOURCE_DIR) + "/" + p;
}

// 40 m straight, then a left circle; mu everywhere, and optionally mu_y = patch_mu_y from
// patch_start_m to the end (a wet patch inside the bend; mu_x stays).
std::shared_ptr<const leanguard::road::Road> circle_road(double radius_m, double mu,
                                                         double patch_start_m = -1.0,
                                                         double patch_mu_y = 0.0,
                                                         double arc_deg = kArc_deg) {
  std::ostringstream text;
  text << "name: grip\nstart: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\n"
       << "defaults: {width_m: 3.5, mu_x: " << mu << ", mu_y: " << mu << "}\n"
       << "segments:\n  - {type: line, length_m: " << kStraight_m << "}\n"
       << "  - {type: arc, radius_m: " << radius_m << ", direction: left, angle_deg: " << arc_deg
       << "}\n";
  if (patch_start_m >= 0.0) {
    const double road_end_m = kStraight_m + arc_deg * kDeg * radius_m;
    text << "adhesion_patches:\n  - {s_start_m: " << patch_start_m
         << ", s_end_m: " << road_end_m - 1e-6 << ", mu_x: " << mu << ", mu_y: " << patch_mu_y
         << "}\n";
  }
  return std::make_shared<const leanguard::road::Road>(
      leanguard::road::parse_road_yaml(text.str(), "grip.yaml"));
}

ls::Scenario ride(const std::string& vehicle, std::shared_ptr<const leanguard::road::Road> road,
                  double speed_mps, double duration_s) {
  ls::Scenario s = ls::load_scenario(src("config/scenarios/steady_circle_r60.yaml"));
  s.vehicle = lm::load_vehicle_parameters(src("config/vehicles/" + vehicle + ".yaml"));
  s.road = std::move(road);
  s.initial_speed_mps = speed_mps;
  s.speed_profile_mps = leanguard::rider::Profile(speed_mps);
  s.duration_s = duration_s;
  return s;
}

// Height of the combined CoG above O when upright (docs/model.md section 2, chest aligned with the
// body): at roll phi it sits H cos(phi) up and H |sin(phi)| toward the lean.
double upright_cog_height_m(const lm::VehicleParameters& p) {
  return (p.main_body.mass_kg * p.main_body.cog_height_m +
          p.chest.mass_kg * (p.chest.joint_height_m + p.chest.cog_above_joint_m)) /
         p.total_mass_kg();
}

// Inverse of the saturation y = x / (1 + x^8)^(1/8) (docs/model.md section 4), for 0 <= y < 1.
double unsaturated(double y) {
  return y / std::pow(1.0 - std::pow(y, 8.0), 1.0 / 8.0);
}

struct Utilization {
  double front = 0.0, rear = 0.0;
};

// Quasi-static utilization of both tyres of a vehicle without crown radius and wheel spin
// (paper.yaml) riding a left circle of radius R at speed u, speeding up at u_dot, on adhesion
// mu (no bank or grade). Newton's laws on the whole vehicle in the yawing frame, the CoG at
// H |sin phi| inside O:
//   lateral   Fyf cos(delta) + Fyr = M r (u - r H |sin phi|)              r = u / R
//   yaw       Lf Fyf cos(delta) - Lr Fyr - tp (Fyf + Fyr) = -M ax H |sin phi|
//             (forward thrust on the contact line, inertia at the CoG inside it: the lateral
//             forces must hold that yaw moment, which unloads the front while accelerating)
//   forward   Fxr = M ax + drag + rolling resistance + Fyf sin(delta)      (drive rear only)
//   loads     Fzf = M (g Lr - H cos(phi) ax) / L,  Fzr = M (g Lf + H cos(phi) ax) / L
// with ax = u_dot - r v. v and delta follow from the slip angles the forces need (the linear
// tyre law through the inverted saturation) and the kinematics
//   alpha_r = -atan((v - Lr r) / u),  alpha_f = delta - atan((v + Lf r) / u);
// a few fixed-point passes settle them (they change the result by < 1 %). The roll is the
// point-mass atan(u r / g): it enters only through cos and sin of small corrections.
Utilization quasi_static_utilization(const lm::VehicleParameters& p, double u, double radius_m,
                                     double u_dot, double mu_x, double mu_y) {
  const double m = p.total_mass_kg();
  const double lf = p.front_contact_ahead_m, lr = p.rear_contact_behind_m, l = lf + lr;
  const double tp = p.front_tyre.pneumatic_trail_m;  // both tyres have the same trail
  const double r = u / radius_m;
  const double roll = -std::atan(u * r / kG);  // left turn: phi < 0
  const double h = upright_cog_height_m(p);
  const double inside_m = h * std::abs(std::sin(roll));
  const double hg = h * std::cos(roll);
  const auto& res = p.resistance;
  const double resistance_n = 0.5 * res.air_density_kgpm3 * res.drag_area_m2 * u * u +
                              res.rolling_resistance_coeff * m * kG;
  const double lateral_n = m * r * (u - r * inside_m);
  double v = 0.0, delta = 0.0;
  Utilization out;
  for (int pass = 0; pass < 20; ++pass) {
    const double ax = u_dot - r * v;
    const double c = std::cos(delta);
    const double fyf = (lateral_n * (lr + tp) - m * ax * inside_m) / (l * c - tp * (1.0 - c));
    const double fyr = lateral_n - fyf * c;
    const double fzf = m * (kG * lr - hg * ax) / l;
    const double fzr = m * (kG * lf + hg * ax) / l;
    const double fxr = m * ax + resistance_n + fyf * std::sin(delta);
    const double cap_f = mu_y * fzf;
    const double cap_r =
        mu_y * fzr * std::sqrt(std::max(0.0, 1.0 - std::pow(fxr / (mu_x * fzr), 2)));
    out = {fyf / (mu_y * fzf), std::hypot(fxr / (mu_x * fzr), fyr / (mu_y * fzr))};
    if (!(fyf < cap_f && fyr < cap_r)) break;  // beyond the limit: utilization is all we need
    const auto slip = [&](const lm::TyreParameters& t, double fy, double fz, double cap) {
      return (unsaturated(fy / cap) * cap / fz + t.camber_stiffness_per_rad * roll) /
             t.cornering_stiffness_per_rad;
    };
    const double alpha_f = slip(p.front_tyre, fyf, fzf, cap_f);
    const double alpha_r = slip(p.rear_tyre, fyr, fzr, cap_r);
    v = lr * r - u * std::tan(alpha_r);
    delta = alpha_f + std::atan((v + lf * r) / u);
  }
  return out;
}

double max_utilization(const ls::RunResult& r, double t_from_s, double t_to_s) {
  double worst = 0.0;
  for (const auto& row : r.rows) {
    if (row.t_s < t_from_s || row.t_s > t_to_s) continue;
    worst = std::max({worst, row.util_front, row.util_rear});
  }
  return worst;
}

// --- 1. A wet patch inside the bend ---------------------------------------------------------
// Steady on the circle at u, the front contact reaches s_patch (mu_y drops to mu_wet) at
//   t_c = (s_patch - Lf - s0) / u
// give or take the lane's s running at u_v / (1 - kappa e_y) instead of u (e_y the lateral
// offset, inside positive; u_v the vehicle's speed, off u by the speed controller's error): the
// bound dt_c below integrates both along the ride.
// The plant reads the adhesion at each output sample (zero-order hold, period dt), so the front
// tyre gets the wet mu at the first sample after t_c. Its relaxed lateral force is then still
// the dry one, (a / (mu_wet g)) (Lr + tp) / Lr times the new cap (closed form above, at
// u_dot = 0): with that ratio >= 1.6 the tyre is past 99.5 % of cap at the first sample after
// t_c. The rear contact reaches the patch L / u = 0.09 s later and its ask is past the band too.
// Whether a tyre then stays in the band for the detector's 0.2 s is the rider's doing, not the
// tyre's: the rider steers into the fall the front's lost force starts, and a hard steer drags
// the front, loads it and raises its cap faster than its relaxed force follows. So the test
// takes the tyre the detector names and asks what the detector's definition says of it: it
// entered the band at the first sample after its contact reached the patch, it stayed there,
// and the slide comes 0.2 s after that entry (within the output period and the lane's s-rate
// error); if the front stayed 0.2 s, the front is the tyre named.
// The same ride on the dry road (0.47 g of mu 1.0, linear range) and with a patch of mu_y 0.8
// (demand 0.6 of the grip) has no event.

struct WetCase {
  std::string vehicle;
  double radius_m, speed_kmh, mu_wet;
};

TEST(GripWetPatch, SlideComesTheDetectorsDelayAfterATyreReachesThePatch) {
  const WetCase cases[] = {{"paper", 60.0, 60.0, 0.28},
                           {"paper", 120.0, 80.0, 0.25},
                           {"sport_tourer", 60.0, 60.0, 0.28}};
  for (const WetCase& c : cases) {
    const double u = c.speed_kmh / 3.6;
    const double a = u * u / c.radius_m;
    const double s_patch = kStraight_m + 150.0;
    ls::Scenario sc = ride(c.vehicle, circle_road(c.radius_m, 1.0, s_patch, c.mu_wet), u, 0.0);
    const auto& p = sc.vehicle;
    const double lf = p.front_contact_ahead_m, lr = p.rear_contact_behind_m;
    const double tp = p.front_tyre.pneumatic_trail_m;
    const double ask = a / (c.mu_wet * kG) * (lr + tp) / lr;
    ASSERT_GE(ask, 1.6) << "the case must ask well past the 1.5 x cap the band needs";
    // The rear's share of the lateral force, Fyr / Fzr = (a / g) (Lf - tp) / Lf, on the wet cap.
    const double rear_ask = a / (c.mu_wet * kG) * (lf - tp) / lf;
    ASSERT_GE(rear_ask, 1.5) << "the rear must ask past the band too";
    const double t_c = (s_patch - lf - sc.initial_s_m) / u;
    sc.duration_s = t_c + 1.5;
    const double dt = 1.0 / sc.output_rate_hz;
    const ls::RunResult r = ls::run_scenario(sc);
    std::ostringstream name;
    name << c.vehicle << " R " << c.radius_m << " m " << c.speed_kmh << " km/h, mu_y " << c.mu_wet;
    const std::string label = name.str();
    ASSERT_TRUE(r.first_event.has_value()) << label;
    const li::LossOfControlEvent& e = *r.first_event;
    EXPECT_EQ(e.kind, li::LossOfControlKind::kSlide) << label;
    ASSERT_TRUE(e.cause == li::SlideCause::kFrontSaturated ||
                e.cause == li::SlideCause::kRearSaturated)
        << label;
    const bool front_named = e.cause == li::SlideCause::kFrontSaturated;
    // |s(t) - s0 - u t| <= integral of |s_dot - u| dt, with s_dot = u_v / (1 - kappa e_y) (the
    // heading error's cos is second order): the ride's own offset and speed bound it.
    double s_error_m = 0.0;
    for (const auto& row : r.rows) {
      if (row.t_s >= t_c) break;
      const double k_e = std::abs(row.curvature_1pm * row.lateral_offset_m);
      s_error_m += dt * (std::abs(row.speed_mps - u) + row.speed_mps * k_e / (1.0 - k_e));
    }
    const double dt_c = s_error_m / u;
    // Before the patch the tyres are in their linear range (< 60 % of cap).
    EXPECT_LT(max_utilization(r, 3.0, t_c - 0.1), 0.6) << label;
    // Sampled-s form of the bound: the sample where a contact's s first reaches the patch is
    // where that tyre's band starts.
    const auto first_on_patch = [&](double contact_ahead_m) {
      for (const auto& row : r.rows) {
        if (row.s_m + contact_ahead_m >= s_patch) return &row;
      }
      return static_cast<const decltype(r.rows)::value_type*>(nullptr);
    };
    const auto* front_on = first_on_patch(lf);
    const auto* rear_on = first_on_patch(-lr);
    ASSERT_NE(front_on, nullptr) << label;
    ASSERT_NE(rear_on, nullptr) << label;
    EXPECT_NEAR(front_on->t_s, t_c, dt_c + dt) << label << ": the lane's s advances at u";
    EXPECT_NEAR(rear_on->t_s, t_c + (lf + lr) / u, dt_c + dt) << label;
    EXPECT_GE(front_on->util_front, kBandUtilization) << label << ": the front's ask " << ask;
    EXPECT_GE(rear_on->util_rear, kBandUtilization) << label;
    const auto in_band_since = [&](double entry_s, bool front) {
      for (const auto& row : r.rows) {
        if (row.t_s < entry_s - 1e-9 || row.t_s > entry_s + kBandDuration_s + 1e-9) continue;
        if ((front ? row.util_front : row.util_rear) < kBandUtilization) return false;
      }
      return true;
    };
    const double entry_s = front_named ? front_on->t_s : rear_on->t_s;
    EXPECT_TRUE(in_band_since(entry_s, front_named)) << label;
    if (in_band_since(front_on->t_s, true)) {
      EXPECT_TRUE(front_named) << label;
    }
    EXPECT_NEAR(e.time_s, entry_s + kBandDuration_s, 1e-6) << label;
    const double lead_s = e.time_s - (t_c + kBandDuration_s);
    EXPECT_GE(lead_s, -dt_c) << label;
    EXPECT_LE(lead_s, (lf + lr) / u + dt + dt_c) << label;
    EXPECT_EQ(r.rows.back().event, "slide") << label;
    std::cout << "[ " << label << ": asks " << ask << " x cap; front contact at the patch t_c "
              << t_c << " s (sampled " << front_on->t_s << " s), " << li::describe(e)
              << ", event - (t_c + 0.2 s) = " << lead_s << " s, bound [" << -dt_c << ", "
              << (lf + lr) / u + dt + dt_c << "] s ]\n";

    // Enough grip: dry road, and a patch that still gives mu_y 0.8.
    for (double mu_y : {1.0, 0.8}) {
      ls::Scenario ok = ride(c.vehicle, circle_road(c.radius_m, 1.0, s_patch, mu_y), u, t_c + 3.0);
      const ls::RunResult rk = ls::run_scenario(ok);
      EXPECT_FALSE(rk.first_event.has_value())
          << label << " with mu_y " << mu_y << ": " << li::describe(*rk.first_event);
      EXPECT_LT(max_utilization(rk, 0.0, ok.duration_s), kBandUtilization) << label;
    }
  }
}

// --- 2. A slow speed ramp on a circle ---------------------------------------------------------
// Uniform mu; the speed profile holds u0 until t0 (settled on the circle), then ramps at u_dot.
// The quasi-static closed form above gives each tyre's utilization as a function of speed, so
// of time: u(t) = u0 + u_dot (t - t0). It first has to be checked against the plant where the
// plant is steady: the same ramp held 1 m/s short of the limit must give the closed form's
// utilization (to 0.2 %, the neglected lane offset, sideslip in the CoG's path and yaw-inertia
// terms) and no event.
// The slide detector fires 0.2 s after the tyre enters the 99.5 % band. Quasi-statically that
// is where the closed form reaches 0.995, but the plant is not quite quasi-static there:
//   - front-limited: the rider steers through the front tyre, whose local cornering stiffness
//     d Fy / d Fy_lin = (1 + x^8)^(-9/8) has fallen to 9 % of linear at 98.5 % of cap; the
//     roll/path loop loses its authority and the ride lets go a little before 0.995;
//   - rear-limited: the ramp's lag (relaxation, yaw, path loop) lets the plant trail the
//     closed form by a fraction of a percent.
// So the test asks that, 0.2 s before the event, the limiting tyre's closed-form utilization be
// within [0.97, 1.01]: no slide while the tyres have 3 % in reserve, and no ride on past the
// cap. At these ramps that is a window of a few seconds, placed from first principles and
// printed with the event; the limiting tyre (front or rear, cause of the slide) is the closed
// form's too, for cases where the two differ by > 4 %.
TEST(GripSpeedRamp, SlideWhereTheQuasiStaticUtilizationReachesTheCap) {
  struct RampCase {
    double radius_m, mu, u0_mps, u_dot_mps2;
  };
  // R 60 / mu 0.4: the front tyre limits; R 200 / mu 0.25 at 20 m/s: drag and rolling
  // resistance load the rear's friction ellipse, which limits first.
  for (const RampCase& c : {RampCase{60.0, 0.4, 12.0, 0.1}, RampCase{200.0, 0.25, 16.0, 0.1}}) {
    const double t0 = 10.0;
    const auto road = circle_road(c.radius_m, c.mu, -1.0, 0.0, kRampArc_deg);
    ls::Scenario sc = ride("paper", road, c.u0_mps, 0.0);
    const lm::VehicleParameters& p = sc.vehicle;
    const auto limiting = [&](double u) {
      const Utilization ut = quasi_static_utilization(p, u, c.radius_m, c.u_dot_mps2, c.mu, c.mu);
      return std::max(ut.front, ut.rear);
    };
    // Speed at which the closed form reaches a utilization (bisection; monotone in u).
    const auto speed_at = [&](double target) {
      double lo = c.u0_mps, hi = 40.0;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (limiting(mid) < target ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    };
    const auto time_at = [&](double u) { return t0 + (u - c.u0_mps) / c.u_dot_mps2; };
    ASSERT_LT(limiting(c.u0_mps), 0.8);
    const double u_band = speed_at(kBandUtilization);
    const Utilization at_band =
        quasi_static_utilization(p, u_band, c.radius_m, c.u_dot_mps2, c.mu, c.mu);
    const bool front_first = at_band.front >= at_band.rear;
    ASSERT_GT(std::abs(at_band.front - at_band.rear), 0.04) << "the limiting tyre must be clear";
    const double t_early = time_at(speed_at(0.97)) + kBandDuration_s;
    const double t_late = time_at(speed_at(1.01)) + kBandDuration_s;
    const double t_band = time_at(u_band) + kBandDuration_s;
    const double ramp_s = 200.0;
    sc.speed_profile_mps = leanguard::rider::Profile(
        leanguard::rider::ProfileAxis::kTime,
        {{0.0, c.u0_mps}, {t0, c.u0_mps}, {t0 + ramp_s, c.u0_mps + c.u_dot_mps2 * ramp_s}});
    sc.duration_s = t_late + 2.0;
    ASSERT_LT(kStraight_m + speed_at(1.01) * sc.duration_s,
              kStraight_m + kRampArc_deg * kDeg * c.radius_m)
        << "the circle must be long enough for the ride";
    const ls::RunResult r = ls::run_scenario(sc);
    std::ostringstream label;
    label << "R " << c.radius_m << " mu " << c.mu << ", ramp " << c.u_dot_mps2 << " m/s^2 from "
          << c.u0_mps << " m/s";
    ASSERT_TRUE(r.first_event.has_value()) << label.str();
    const li::LossOfControlEvent& e = *r.first_event;
    EXPECT_EQ(e.kind, li::LossOfControlKind::kSlide) << label.str();
    EXPECT_EQ(e.cause,
              front_first ? li::SlideCause::kFrontSaturated : li::SlideCause::kRearSaturated)
        << label.str();
    EXPECT_GE(e.time_s, t_early) << label.str();
    EXPECT_LE(e.time_s, t_late) << label.str();
    const double u_entry = c.u0_mps + c.u_dot_mps2 * (e.time_s - kBandDuration_s - t0);
    const Utilization at_entry =
        quasi_static_utilization(p, u_entry, c.radius_m, c.u_dot_mps2, c.mu, c.mu);
    std::cout << "[ " << label.str() << ": closed form reaches 0.995 at " << u_band << " m/s ("
              << (front_first ? "front" : "rear") << " limits: " << at_band.front << " / "
              << at_band.rear << "), slide expected in [" << t_early << ", " << t_late
              << "] s (0.995: " << t_band << " s); " << li::describe(e)
              << "; closed form at the band entry " << at_entry.front << " / " << at_entry.rear
              << " ]\n";

    // Enough grip: the same ramp held 1 m/s short of the band speed; no event, and the plant's
    // steady utilization is the closed form's.
    ls::Scenario ok = ride("paper", road, c.u0_mps, 0.0);
    const double u_hold = u_band - 1.0;
    const double t_hold = time_at(u_hold);
    ok.speed_profile_mps = leanguard::rider::Profile(
        leanguard::rider::ProfileAxis::kTime, {{0.0, c.u0_mps}, {t0, c.u0_mps}, {t_hold, u_hold}});
    ok.duration_s = t_hold + 8.0;
    const ls::RunResult rk = ls::run_scenario(ok);
    EXPECT_FALSE(rk.first_event.has_value())
        << label.str() << ": " << li::describe(*rk.first_event);
    const Utilization held = quasi_static_utilization(p, u_hold, c.radius_m, 0.0, c.mu, c.mu);
    double front = 0.0, rear = 0.0;
    int n = 0;
    for (const auto& row : rk.rows) {
      if (row.t_s < ok.duration_s - 2.0) continue;
      front += row.util_front;
      rear += row.util_rear;
      ++n;
    }
    front /= n;
    rear /= n;
    EXPECT_NEAR(front, held.front, 0.002) << label.str() << " held at " << u_hold;
    EXPECT_NEAR(rear, held.rear, 0.002) << label.str() << " held at " << u_hold;
    std::cout << "[   held at " << u_hold << " m/s: utilization front / rear " << front << " / "
              << rear << ", closed form " << held.front << " / " << held.rear << " ]\n";
  }
}

// Map against truth (a scenario's true_adhesion): the plant's tyres ride on the true mu, the
// road file's map is only the map. A steady turn at 0.6 g on R 60 (started in the turn) asks
// 0.75 of a 0.8 map's grip: it holds on the map, and slides on a truth of half the map (its
// linear force would ask 1.5 times the 0.4 cap: the detector's band). A mapped wet patch
// (0.3, which the turn cannot ride: 2 times its cap) that is dry in truth (0.8) is ridden
// through; the same road without the truth slides there.
TEST(GripTrueAdhesion, TheTyresFollowTheTruthNotTheMap) {
  const double radius = 60.0, speed = std::sqrt(0.6 * kG * radius);
  const auto run = [&](std::shared_ptr<const leanguard::road::Road> road,
                       const leanguard::rider::TrueAdhesion& truth, const char* label) {
    ls::Scenario sc = ride("sport_tourer", std::move(road), speed, 6.0);
    sc.initial_s_m = kStraight_m + 20.0;
    sc.true_adhesion = truth;
    ls::ScenarioStepper stepper(sc);
    double mu_y_front = 0.0, peak = 0.0;
    while (!stepper.done()) {
      mu_y_front = std::max(mu_y_front, stepper.inputs().front_adhesion.mu_y);
      const lm::DipEvaluation e = stepper.evaluation();
      peak = std::max({peak, e.front.utilization, e.rear.utilization});
      stepper.advance();
    }
    std::cout << "[ " << label << ": peak utilization " << peak << ", event "
              << (stepper.first_event() ? li::kind_name(stepper.first_event()->kind) : "none")
              << " ]\n";
    return std::make_pair(stepper.first_event().has_value(), stepper.row().mu_y_true);
  };
  const auto dry = circle_road(radius, 0.8);
  const auto on_map = run(dry, {}, "map 0.8, truth = map");
  EXPECT_FALSE(on_map.first);
  EXPECT_DOUBLE_EQ(on_map.second, 0.8);
  const auto optimistic = run(dry, {0.5, {}}, "map 0.8, truth 0.4 (scale 0.5)");
  EXPECT_TRUE(optimistic.first);
  EXPECT_DOUBLE_EQ(optimistic.second, 0.4);

  const double patch_start = kStraight_m + 60.0, patch_end = kStraight_m + 90.0;
  std::ostringstream text;
  text << "name: mapped_wet\nstart: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}\n"
       << "defaults: {width_m: 3.5, mu_x: 0.8, mu_y: 0.8}\n"
       << "segments:\n  - {type: line, length_m: " << kStraight_m << "}\n"
       << "  - {type: arc, radius_m: " << radius << ", direction: left, angle_deg: " << kArc_deg
       << "}\nadhesion_patches:\n  - {s_start_m: " << patch_start << ", s_end_m: " << patch_end
       << ", mu_x: 0.8, mu_y: 0.3}\n";
  const auto mapped_wet = std::make_shared<const leanguard::road::Road>(
      leanguard::road::parse_road_yaml(text.str(), "mapped_wet.yaml"));
  EXPECT_TRUE(run(mapped_wet, {}, "mapped wet patch 0.3, truth = map").first);
  const leanguard::rider::TrueAdhesion dry_patch{1.0, {{patch_start, patch_end, 0.8, 0.8}}};
  EXPECT_FALSE(run(mapped_wet, dry_patch, "mapped wet patch 0.3, dry in truth").first);
}

}  // namespace
