// Batch real-time factor (issue 4): the default scenario (60 s, 200 Hz output) with CVODE at the
// scenario's tolerances and with the fixed-step RK4 baseline, both against a tight CVODE
// reference (rtol 1e-10). Prints simulated seconds per wall second, the largest roll deviation
// from the reference (accuracy requirement: 0.05 deg) and the CVODE / RK4 speed ratio.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "sim/scenario/batch_run.hpp"

namespace ls = leanguard::scenario;

namespace {

struct Timed {
  ls::RunResult result;
  double wall_s;
};

Timed timed(const ls::Scenario& sc, const ls::RunOptions& options, int repeats) {
  Timed best{{}, 1e9};
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    ls::RunResult r = ls::run_scenario(sc, options);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (wall < best.wall_s) best = {std::move(r), wall};
  }
  return best;
}

double max_roll_error_deg(const ls::RunResult& a, const ls::RunResult& b) {
  double worst = 0.0;
  const std::size_t n = std::min(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < n; ++i) {
    worst = std::max(worst, std::abs(a.rows[i].roll_rad - b.rows[i].roll_rad));
  }
  return worst * 180.0 / 3.14159265358979323846;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1] : std::string(LEANGUARD_SOURCE_DIR) + "/config/scenarios/default.yaml";
  ls::Scenario sc = ls::load_scenario(path);
  const double simulated_s = sc.duration_s;
  ls::Scenario tight = sc;
  tight.relative_tolerance = 1e-10;
  tight.absolute_tolerance_scale = 1e-3;
  const Timed reference = timed(tight, {}, 1);

  std::printf("scenario %s: %.0f s at %.0f Hz output\n", sc.name.c_str(), simulated_s,
              sc.output_rate_hz);
  const Timed cvode = timed(sc, {}, 3);
  std::printf("cvode  rtol %.0e: %7.1f x real time, max roll error %.4f deg, %ld steps, %ld rhs\n",
              sc.relative_tolerance, simulated_s / cvode.wall_s,
              max_roll_error_deg(cvode.result, reference.result), cvode.result.statistics.steps,
              cvode.result.statistics.rhs_evaluations);
  for (double rtol : {1e-5, 1e-4}) {
    ls::Scenario loose = sc;
    loose.relative_tolerance = rtol;
    loose.absolute_tolerance_scale = rtol / 1e-7;
    const Timed t = timed(loose, {}, 3);
    std::printf("cvode  rtol %.0e: %7.1f x real time, max roll error %.4f deg\n", rtol,
                simulated_s / t.wall_s, max_roll_error_deg(t.result, reference.result));
  }
  double rk4_speed = 0.0;
  for (double h : {0.005, 0.0025, 0.001}) {
    ls::RunOptions o;
    o.integrator = ls::Integrator::kRk4;
    o.rk4_max_step_s = h;
    const Timed t = timed(sc, o, 3);
    const double err = max_roll_error_deg(t.result, reference.result);
    std::printf("rk4    h %.4f s: %7.1f x real time, max roll error %.4f deg\n", h,
                simulated_s / t.wall_s, err);
    if (err <= 0.05 && rk4_speed == 0.0) rk4_speed = simulated_s / t.wall_s;
  }
  std::printf("ratio cvode(scenario tolerances) / rk4(coarsest step within 0.05 deg): %.3f\n",
              rk4_speed > 0 ? (simulated_s / cvode.wall_s) / rk4_speed : 0.0);
  std::printf("target: >= 500x real time for cvode\n");
  return 0;
}
