// One full risk assessment (section 7 now + section 8 over a 300-point horizon) on the
// sport-tourer: median and p99 wall time, against a brute-force scan baseline measured in the
// same run (E_f, E_r and a_y on a 0.05 deg roll grid with linear interpolation, i.e. the 0.01
// deg accuracy the tests ask for, at the current point and at every horizon sample), and the
// issue's target (median <= 50 us).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "components/risk/risk.hpp"
#include "components/vehicle/vehicle_parameters_yaml.hpp"

namespace lr = leanguard::risk;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// One sample of a country-road bend 300 m long at s_in_bend: straight, clothoid entry, arc of
// curvature kappa, clothoid exit, straight; bank -0.02 rad, mu 0.7.
lr::HorizonPoint bend_sample(double s_m, double s_in_bend, double kappa) {
  lr::HorizonPoint p;
  p.s_m = s_m;
  const double s = s_in_bend;
  if (s >= 60.0 && s < 120.0) {
    p.curvature_1pm = kappa * (s - 60.0) / 60.0;
    p.dcurvature_ds_1pm2 = kappa / 60.0;
  } else if (s >= 120.0 && s < 220.0) {
    p.curvature_1pm = kappa;
  } else if (s >= 220.0 && s < 280.0) {
    p.curvature_1pm = kappa * (280.0 - s) / 60.0;
    p.dcurvature_ds_1pm2 = -kappa / 60.0;
  }
  p.bank_rad = -0.02;
  p.mu_x = p.mu_y = 0.7;
  return p;
}

// The 80 m bend on a 1 m grid.
std::vector<lr::HorizonPoint> bend() {
  std::vector<lr::HorizonPoint> h;
  for (int k = 0; k < 300; ++k) h.push_back(bend_sample(k, k, 1.0 / 80.0));
  return h;
}

struct Stats {
  double median_us, p99_us;
};

Stats stats(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t[static_cast<std::size_t>(0.99 * static_cast<double>(t.size() - 1))]};
}

// The baseline: every root by scanning.
double scan_assessment(const lr::RiskVehicle& v, const lr::OperatingPoint& now,
                       const std::vector<lr::HorizonPoint>& h) {
  const double step = 0.05 * kDeg, limit = 80.0 * kDeg;
  auto scan_point = [&](const lr::OperatingPoint& p, bool interval) {
    const double target = p.curvature_1pm * p.speed_mps * p.speed_mps;
    double prev_phi = -limit, prev_f = 0.0, prev_g = 0.0, equ = 0.0, lo = 0.0, hi = 0.0, util = 0.0;
    bool inside = false;
    for (double phi = -limit; phi <= limit; phi += step) {
      const lr::RollEvaluation e = lr::evaluate_roll(v, p, phi, 0.0);
      const double f = e.lateral_acceleration_mps2 - target;
      const double g = std::max(e.front_ellipse, e.rear_ellipse) - 1.0;
      if (phi > -limit) {
        if (prev_f > 0.0 && f <= 0.0) {
          equ = prev_phi + step * prev_f / (prev_f - f);
          util = std::sqrt(1.0 + prev_g + (g - prev_g) * (equ - prev_phi) / step);
        }
        if (interval && !inside && prev_g > 0.0 && g <= 0.0) {
          lo = prev_phi + step * prev_g / (prev_g - g);
          inside = true;
        }
        if (interval && inside && prev_g <= 0.0 && g > 0.0)
          hi = prev_phi + step * prev_g / (prev_g - g);
      }
      prev_phi = phi;
      prev_f = f;
      prev_g = g;
    }
    return equ + lo + hi + util;
  };
  double sink = scan_point(now, true);
  for (const lr::HorizonPoint& x : h) {
    lr::OperatingPoint p = now;
    const double u_sq =
        now.speed_mps * now.speed_mps + 2.0 * now.longitudinal_acceleration_mps2 * x.s_m;
    p.speed_mps = std::sqrt(std::max(u_sq, 0.0));
    p.curvature_1pm = x.curvature_1pm;
    p.dcurvature_ds_1pm2 = x.dcurvature_ds_1pm2;
    p.bank_rad = x.bank_rad;
    p.mu_x_max = x.mu_x;
    p.mu_y_max = x.mu_y;
    p.chest_lean_rate_radps = 0.0;
    sink += scan_point(p, false);
  }
  return sink;
}

// A ride for the incremental assessment: bends of this shape repeated along 3 km (R 80 m and
// R 50 m, clothoids between), sampled at 200 Hz like the state topic. The speed follows a
// slow braking/acceleration cycle and the chest lean sways, as they do on the plant's rides, so
// that no input repeats exactly from one sample to the next.
struct Ride {
  std::vector<lr::HorizonPoint> road;  // 1 m grid from s = 0
  std::vector<lr::OperatingPoint> points;
  std::vector<double> s_m;
};

Ride ride() {
  Ride r;
  for (int k = 0; k < 3000; ++k) {
    const double kappa = ((k / 300) % 2 == 0 ? 1.0 : -1.6) / 80.0;  // left R 80, right R 50
    r.road.push_back(bend_sample(k, k % 300, kappa));
  }
  const double dt = 0.005;
  double s = 0.0, u = 22.0;
  for (int i = 0; i < 4000; ++i) {
    const double t = i * dt;
    lr::OperatingPoint p;
    p.longitudinal_acceleration_mps2 = 0.8 * std::sin(0.4 * t);
    p.speed_mps = u;
    const lr::HorizonPoint& here = r.road[static_cast<std::size_t>(s)];
    p.curvature_1pm = here.curvature_1pm;
    p.dcurvature_ds_1pm2 = here.dcurvature_ds_1pm2;
    p.chest_lean_rad = 0.03 * std::sin(1.3 * t);
    p.chest_lean_rate_radps = 0.039 * std::cos(1.3 * t);
    p.bank_rad = here.bank_rad;
    p.mu_x_max = p.mu_y_max = 0.7;
    p.measured_roll_rad = -std::atan(p.curvature_1pm * u * u / 9.81);
    r.points.push_back(p);
    r.s_m.push_back(s);
    s += u * dt;
    u += p.longitudinal_acceleration_mps2 * dt;
  }
  return r;
}

// The 300 grid points at or ahead of s (a window cut from the absolute grid, as the node does).
std::span<const lr::HorizonPoint> window(const Ride& r, double s_m) {
  const auto first = static_cast<std::size_t>(std::ceil(s_m));
  return std::span<const lr::HorizonPoint>(r.road).subspan(first, 300);
}

struct RideTimes {
  std::vector<double> fresh_us, memory_us;
  double worst_envelope_mps = 0.0, worst_safe_mps = 0.0;
};

// The ride assessed from scratch and with a SafeSpeedMemory, in alternating rounds so that the
// machine's load falls on both alike; the two answers are compared at every sample.
RideTimes time_ride(const lr::RiskVehicle& v, const Ride& r, volatile double& sink) {
  RideTimes out;
  std::vector<lr::RiskAssessment> fresh(r.points.size());
  for (int round = 0; round < 3; ++round) {
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      const auto t0 = Clock::now();
      fresh[i] = lr::assess(v, r.points[i], r.s_m[i], window(r, r.s_m[i]));
      const auto t1 = Clock::now();
      out.fresh_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    lr::SafeSpeedMemory memory;
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      const auto t0 = Clock::now();
      const lr::RiskAssessment a =
          lr::assess(v, r.points[i], r.s_m[i], window(r, r.s_m[i]), {}, {}, &memory);
      const auto t1 = Clock::now();
      out.memory_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      sink = sink + a.advice.envelope_medium_mps;
      const lr::AdviceResult& x = a.advice;
      const lr::AdviceResult& y = fresh[i].advice;
      out.worst_envelope_mps =
          std::max({out.worst_envelope_mps, std::abs(x.envelope_low_mps - y.envelope_low_mps),
                    std::abs(x.envelope_medium_mps - y.envelope_medium_mps),
                    std::abs(x.envelope_strong_mps - y.envelope_strong_mps)});
      out.worst_safe_mps =
          std::max(out.worst_safe_mps, std::abs(x.hazard.v_safe_mps - y.hazard.v_safe_mps));
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  // No options: anything on the command line is a mistake, reported like the nodes do.
  if (argc > 1) {
    const std::string arg = argv[1];
    if (arg == "--help" || arg == "-h") {
      std::printf("usage: risk_bench (no options)\n");
      return 0;
    }
    std::fprintf(stderr, "risk_bench: unknown argument %s (it takes none)\n", arg.c_str());
    return 2;
  }
  const lr::RiskVehicle v(leanguard::model::load_vehicle_parameters(
      std::string(LEANGUARD_SOURCE_DIR) + "/config/vehicles/sport_tourer.yaml"));
  const std::vector<lr::HorizonPoint> h = bend();
  lr::OperatingPoint now;
  now.speed_mps = 22.0;
  now.longitudinal_acceleration_mps2 = -0.8;
  now.curvature_1pm = 0.004;
  now.dcurvature_ds_1pm2 = 1e-4;
  now.chest_lean_rad = -0.05;
  now.chest_lean_rate_radps = 0.02;
  now.bank_rad = -0.02;
  now.mu_x_max = now.mu_y_max = 0.7;
  now.measured_roll_rad = -0.12;

  volatile double sink = 0.0;
  // Five rounds, so that the spread caused by other load on the (shared) machine shows; the
  // pooled median and p99 are the figures, the per-round medians their spread.
  constexpr int kRounds = 5, kPerRound = 1000, kWarmup = 100;
  for (int i = 0; i < kWarmup; ++i) {
    const lr::RiskAssessment a = lr::assess(v, now, 0.0, h);
    sink = sink + a.now.phi_max_rad + a.ahead.safe_speed_mps;
  }
  std::vector<double> fast, round_medians;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<double> times;
    for (int i = 0; i < kPerRound; ++i) {
      const auto t0 = Clock::now();
      const lr::RiskAssessment a = lr::assess(v, now, 0.0, h);
      const auto t1 = Clock::now();
      sink = sink + a.now.phi_max_rad + a.ahead.safe_speed_mps;
      times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    round_medians.push_back(stats(times).median_us);
    fast.insert(fast.end(), times.begin(), times.end());
  }
  std::vector<double> slow;
  for (int i = 0; i < 12; ++i) {
    const auto t0 = Clock::now();
    sink = sink + scan_assessment(v, now, h);
    const auto t1 = Clock::now();
    if (i >= 2) slow.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  const lr::RiskAssessment a = lr::assess(v, now, 0.0, h);
  const Stats f = stats(fast), s = stats(slow);
  std::sort(round_medians.begin(), round_medians.end());
  std::printf(
      "risk assessment + 300-point preview (sport_tourer): median %.1f us, p99 %.1f us "
      "(%zu runs; round medians %.1f-%.1f us)\n",
      f.median_us, f.p99_us, fast.size(), round_medians.front(), round_medians.back());
  std::printf("brute-force scan baseline (0.05 deg grid): median %.0f us, p99 %.0f us (%zu runs)\n",
              s.median_us, s.p99_us, slow.size());
  std::printf("speed-up against the baseline: %.0fx (median)\n", s.median_us / f.median_us);
  constexpr double kTargetMedian_us = 50.0;  // > 100 vehicles at 200 Hz per core
  std::printf("target: median <= %.0f us -> %s; vehicles served at 200 Hz by one core: %.0f\n",
              kTargetMedian_us, f.median_us <= kTargetMedian_us ? "met" : "NOT MET",
              1e6 / (200.0 * f.median_us));
  std::printf(
      "result: phi_equ %.3f deg, [%.2f, %.2f] deg, peak util %.3f at %.0f m, safe %.2f "
      "km/h, decel %.2f m/s^2, %zu points\n",
      a.now.phi_equ_rad / kDeg, a.now.phi_min_rad / kDeg, a.now.phi_max_rad / kDeg,
      a.ahead.peak_utilization, a.ahead.peak_s_m, a.ahead.safe_speed_mps * 3.6,
      a.ahead.required_deceleration_mps2, a.ahead.points_assessed);
  const RideTimes ride_times = time_ride(v, ride(), sink);
  const Stats rf = stats(ride_times.fresh_us), rm = stats(ride_times.memory_us);
  std::printf(
      "ride (4000 samples at 200 Hz, 300-point window, 3 rounds): from scratch median %.1f us, "
      "p99 %.1f us; with SafeSpeedMemory median %.1f us, p99 %.1f us; ratio %.2fx (median)\n",
      rf.median_us, rf.p99_us, rm.median_us, rm.p99_us, rf.median_us / rm.median_us);
  std::printf(
      "ride: incremental against from scratch, worst |envelope difference| %.1e m/s, worst "
      "|hazard v_safe difference| %.1e m/s\n",
      ride_times.worst_envelope_mps, ride_times.worst_safe_mps);
  return sink == 12345.678 ? 1 : 0;
}
