// Batch real-time factor: the default scenario (60 s, 200 Hz output) with CVODE and with
// the fixed-step RK4 baseline, both against a tight CVODE reference (rtol 1e-10). Prints
// simulated seconds per wall second, the largest roll deviation from the reference (accuracy
// requirement: 0.05 deg), the solver work per output interval, and the CVODE / RK4 speed ratio
// at equal accuracy.
//
//   batch_bench [SCENARIO.yaml] [--profile RTOL]
//
// The headline CVODE figure is the loosest tolerance of the sweep whose roll error stays within
// HALF the requirement (0.025 deg): the other half is the margin for other rides, whose error
// is not measured here. --profile runs only CVODE at RTOL, 20 times (for perf / callgrind).
// Wall times are the best of several runs: the machine is shared, the minimum is the least
// disturbed one.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "components/common/config/config_error.hpp"
#include "harness/batch/batch_run.hpp"

namespace ls = leanguard::scenario;

namespace {

constexpr double kRequirementDeg = 0.05;
constexpr double kHeadlineBudgetDeg = 0.5 * kRequirementDeg;
constexpr int kRepeats = 5;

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

// The sweep keeps the absolute tolerances in proportion to the relative one (the defaults are
// scaled for rtol 1e-7), so both loosen together.
ls::Scenario with_tolerance(ls::Scenario sc, double rtol) {
  sc.relative_tolerance = rtol;
  sc.absolute_tolerance_scale = rtol / 1e-7;
  return sc;
}

struct Line {
  double rtol = 0.0;
  double speed = 0.0;  // simulated s per wall s
  double error_deg = 0.0;
};

Line report_cvode(const char* label, const ls::Scenario& sc, const ls::RunResult& reference) {
  const Timed t = timed(sc, {}, kRepeats);
  const auto& st = t.result.statistics;
  const double intervals = static_cast<double>(std::max(1L, t.result.samples - 1));
  const Line line{sc.relative_tolerance, sc.duration_s / t.wall_s,
                  max_roll_error_deg(t.result, reference)};
  std::printf(
      "cvode %-9s rtol %.0e: %7.1f x real time, max roll error %.4f deg | per interval: %.2f "
      "steps, %.2f rhs, %.3f jacobians, %.2f root evals; %ld restarts, %ld kept histories, %ld "
      "cached jacobians\n",
      label, sc.relative_tolerance, line.speed, line.error_deg,
      static_cast<double>(st.steps) / intervals,
      static_cast<double>(st.rhs_evaluations) / intervals,
      static_cast<double>(st.jacobian_evaluations) / intervals,
      static_cast<double>(st.root_evaluations) / intervals, st.restarts, st.kept_histories,
      st.reused_jacobians);
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = std::string(LEANGUARD_SOURCE_DIR) + "/config/scenarios/default.yaml";
  double profile_rtol = 0.0;
  bool have_path = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--profile") {
      char* end = nullptr;
      profile_rtol = i + 1 < argc ? std::strtod(argv[++i], &end) : 0.0;
      if (end == nullptr || *end != '\0' || !(profile_rtol > 0.0)) {
        std::fprintf(stderr, "batch_bench: --profile needs a positive tolerance\n");
        return 2;
      }
    } else if (arg == "--help" || arg == "-h") {
      std::printf("usage: batch_bench [SCENARIO.yaml] [--profile RTOL]\n");
      return 0;
    } else if (arg.starts_with("-") || have_path) {
      std::fprintf(stderr,
                   "batch_bench: unknown argument %s (usage: batch_bench [SCENARIO.yaml] "
                   "[--profile RTOL])\n",
                   arg.c_str());
      return 2;
    } else {
      path = arg;
      have_path = true;
    }
  }
  ls::Scenario sc;
  try {
    sc = ls::load_scenario(path);
  } catch (const leanguard::config::ConfigError& e) {
    std::fprintf(stderr, "batch_bench: %s\n", e.what());
    return 2;
  }
  if (profile_rtol > 0.0) {
    const Timed t = timed(with_tolerance(sc, profile_rtol), {}, 20);
    std::printf("profile rtol %.0e: %7.1f x real time (best of 20)\n", profile_rtol,
                sc.duration_s / t.wall_s);
    return 0;
  }
  const double simulated_s = sc.duration_s;
  ls::Scenario tight = sc;
  tight.relative_tolerance = 1e-10;
  tight.absolute_tolerance_scale = 1e-3;
  const Timed reference = timed(tight, {}, 1);

  std::printf("scenario %s: %.0f s at %.0f Hz output, reference cvode rtol 1e-10\n",
              sc.name.c_str(), simulated_s, sc.output_rate_hz);
  report_cvode("scenario", sc, reference.result);
  std::vector<Line> sweep;
  for (double rtol : {1e-6, 1e-5, 3e-5, 1e-4}) {
    sweep.push_back(report_cvode("sweep", with_tolerance(sc, rtol), reference.result));
  }
  double rk4_speed = 0.0;
  double rk4_step = 0.0;
  for (double h : {0.005, 0.0025, 0.001}) {
    ls::RunOptions o;
    o.integrator = ls::Integrator::kRk4;
    o.rk4_max_step_s = h;
    const Timed t = timed(sc, o, kRepeats);
    const double err = max_roll_error_deg(t.result, reference.result);
    std::printf("rk4   h %.4f s: %7.1f x real time, max roll error %.4f deg\n", h,
                simulated_s / t.wall_s, err);
    if (err <= kRequirementDeg && rk4_speed == 0.0) {
      rk4_speed = simulated_s / t.wall_s;
      rk4_step = h;
    }
  }
  // Headline: the loosest swept tolerance within the error budget.
  const Line* headline = nullptr;
  for (const Line& l : sweep) {
    if (l.error_deg <= kHeadlineBudgetDeg && (!headline || l.rtol > headline->rtol)) headline = &l;
  }
  if (headline == nullptr) {
    std::printf("no swept tolerance within %.3f deg\n", kHeadlineBudgetDeg);
    return 1;
  }
  std::printf(
      "RESULT cvode rtol %.0e (loosest within %.3f deg; requirement %.2f deg): %.1f x real time, "
      "error %.4f deg; rk4 h %.4f s (coarsest within %.2f deg): %.1f x; ratio cvode / rk4 = "
      "%.3f; target >= 500x: %s\n",
      headline->rtol, kHeadlineBudgetDeg, kRequirementDeg, headline->speed, headline->error_deg,
      rk4_step, kRequirementDeg, rk4_speed, rk4_speed > 0.0 ? headline->speed / rk4_speed : 0.0,
      headline->speed >= 500.0 ? "met" : "NOT met");
  return 0;
}
