// batch_runner SCENARIO --out DIR: runs one scenario in this process (no DDS) and writes
// DIR/trace.csv. Exit codes: 0 done, 2 bad scenario/vehicle/road/rider file (file:line:col:
// key: reason on stderr), 1 any other failure.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>

#include "components/common/config/config_error.hpp"
#include "sim/integrator/loss_of_control.hpp"
#include "sim/scenario/batch_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"LeanGuard batch runner: one scenario, one process, trace.csv"};
  std::string scenario_path;
  std::string out_dir;
  bool rk4 = false;
  app.add_option("scenario", scenario_path, "scenario YAML (config/scenarios/*.yaml)")->required();
  app.add_option("--out", out_dir, "output directory for trace.csv")->required();
  app.add_flag("--rk4", rk4, "fixed-step RK4 baseline instead of CVODE (no events)");
  CLI11_PARSE(app, argc, argv);
  try {
    const leanguard::scenario::Scenario sc = leanguard::scenario::load_scenario(scenario_path);
    leanguard::scenario::RunOptions options;
    if (rk4) options.integrator = leanguard::scenario::Integrator::kRk4;
    const auto start = std::chrono::steady_clock::now();
    const auto result = leanguard::scenario::run_scenario(sc, options);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    leanguard::scenario::write_trace_csv(out_dir, result.rows);
    const double simulated_s = result.rows.empty() ? 0.0 : result.rows.back().t_s;
    std::printf(
        "scenario %s: %ld samples, %.3f s simulated in %.3f s wall (%.0fx real time)%s%s\n",
        sc.name.c_str(), result.samples, simulated_s, wall_s,
        wall_s > 0 ? simulated_s / wall_s : 0.0, result.first_event ? ", first event: " : "",
        result.first_event ? leanguard::integrator::describe(*result.first_event).c_str() : "");
    return 0;
  } catch (const leanguard::config::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "batch_runner: " << e.what() << '\n';
    return 1;
  }
}
