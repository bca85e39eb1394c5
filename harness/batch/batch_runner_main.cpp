// batch_runner SCENARIO --out DIR: runs one scenario through the whole pipeline in this
// process (no DDS: plant, road_map, risk_estimator and warning_arbiter cores in lockstep order,
// docs/scenarios.md) and writes DIR/trace.csv. The node config flags default to the shipped
// files, with the scenario's road and vehicle, so that a distributed run pointed at the same
// files computes the same risk and warning cells. Exit codes: 0 done, 2 bad scenario, vehicle,
// road, rider or node config file (file:line:col: key: reason on stderr), 1 any other failure.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>

#include "components/common/config/config_dir.hpp"
#include "components/common/config/config_error.hpp"
#include "harness/batch/batch_run.hpp"
#include "harness/batch/pipeline.hpp"
#include "sim/integrator/loss_of_control.hpp"

int main(int argc, char** argv) {
  CLI::App app{"LeanGuard batch runner: one scenario, one process, trace.csv"};
  std::string scenario_path;
  std::string out_dir;
  bool rk4 = false;
  bool open_loop = false;
  leanguard::scenario::PipelineConfig pipeline =
      leanguard::scenario::default_pipeline_config(leanguard::config::config_dir());
  app.add_option("scenario", scenario_path, "scenario YAML (config/scenarios/*.yaml)")->required();
  app.add_option("--out", out_dir, "output directory for trace.csv")->required();
  app.add_flag("--rk4", rk4, "fixed-step RK4 baseline instead of CVODE (no events)");
  app.add_option("--road-map-config", pipeline.road_map_config,
                 "road_map node config (its road_file is replaced by the scenario's road)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  app.add_option("--risk-config", pipeline.risk_config,
                 "risk_estimator node config (its vehicle_file is replaced by the scenario's "
                 "vehicle)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  app.add_option("--arbiter-config", pipeline.arbiter_config, "warning_arbiter node config")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  app.add_flag("--open-loop", open_loop,
               "do not feed the warnings to the rider (the ride of a warning source that always "
               "answers NONE); risk and warning cells are still computed");
  CLI11_PARSE(app, argc, argv);
  pipeline.feed_warnings = !open_loop;
  try {
    const leanguard::scenario::Scenario sc = leanguard::scenario::load_scenario(scenario_path);
    leanguard::scenario::RunOptions options;
    if (rk4) options.integrator = leanguard::scenario::Integrator::kRk4;
    const auto start = std::chrono::steady_clock::now();
    // Each row goes to the file as it comes: the memory does not grow with the ride.
    leanguard::scenario::PipelineTraceFile trace(out_dir);
    double simulated_s = 0.0;
    const auto result = leanguard::scenario::run_pipeline(
        sc, pipeline, options, [&](const leanguard::scenario::PipelineSample& sample) {
          trace.write(sample);
          simulated_s = sample.row.t_s;
        });
    trace.close();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto& first_event = result.first_event;
    std::printf("scenario %s: %ld samples, %.3f s simulated in %.3f s wall (%.0fx real time)%s%s\n",
                sc.name.c_str(), result.samples, simulated_s, wall_s,
                wall_s > 0 ? simulated_s / wall_s : 0.0, first_event ? ", first event: " : "",
                first_event ? leanguard::integrator::describe(*first_event).c_str() : "");
    return 0;
  } catch (const leanguard::config::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "batch_runner: " << e.what() << '\n';
    return 1;
  }
}
