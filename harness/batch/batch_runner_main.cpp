// batch_runner SCENARIO --out DIR: runs one scenario through the whole pipeline in this
// process (no DDS: plant, road_map, risk_estimator and warning_arbiter cores in lockstep order,
// docs/scenarios.md) and writes DIR/trace.csv.
// batch_runner --fleet FLEET --out DIR: every vehicle of the fleet (sim/scenario/fleet.hpp) the
// same way, one after the other, each with its own id, and writes DIR/vehicles/ID/trace.csv. The
// node config flags default to the shipped files, with the scenario's road and vehicle, so that a
// distributed run pointed at the same files computes the same risk and warning cells. Exit codes: 0
// done, 2 bad scenario, vehicle, road, rider or node config file (file:line:col: key: reason on
// stderr), 1 any other failure.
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
#include "sim/scenario/fleet.hpp"

namespace {

using namespace leanguard;

// One ride through the pipeline into DIR/trace.csv; prints its line.
void ride(const scenario::Scenario& sc, const scenario::PipelineConfig& pipeline,
          const scenario::RunOptions& options, const std::string& out_dir,
          const std::string& label) {
  const auto start = std::chrono::steady_clock::now();
  // Each row goes to the file as it comes: the memory does not grow with the ride.
  scenario::PipelineTraceFile trace(out_dir);
  double simulated_s = 0.0;
  const auto result =
      scenario::run_pipeline(sc, pipeline, options, [&](const scenario::PipelineSample& sample) {
        trace.write(sample);
        simulated_s = sample.row.t_s;
      });
  trace.close();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& first_event = result.first_event;
  std::printf("%s %s: %ld samples, %.3f s simulated in %.3f s wall (%.0fx real time)%s%s\n",
              label.c_str(), sc.name.c_str(), result.samples, simulated_s, wall_s,
              wall_s > 0 ? simulated_s / wall_s : 0.0, first_event ? ", first event: " : "",
              first_event ? integrator::describe(*first_event).c_str() : "");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"LeanGuard batch runner: one scenario (or a fleet), one process, trace.csv"};
  std::string scenario_path;
  std::string fleet_path;
  std::string out_dir;
  bool rk4 = false;
  bool open_loop = false;
  leanguard::scenario::PipelineConfig pipeline =
      leanguard::scenario::default_pipeline_config(leanguard::config::config_dir());
  auto* scenario_option =
      app.add_option("scenario", scenario_path, "scenario YAML (config/scenarios/*.yaml)");
  app.add_option(
         "--fleet", fleet_path,
         "fleet YAML (config/fleets/*.yaml) instead of a scenario: DIR/vehicles/ID/trace.csv")
      ->excludes(scenario_option);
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
  if (scenario_path.empty() == fleet_path.empty()) {
    std::cerr << "batch_runner: give a scenario or --fleet (try --help)\n";
    return 2;
  }
  pipeline.feed_warnings = !open_loop;
  try {
    leanguard::scenario::RunOptions options;
    if (rk4) options.integrator = leanguard::scenario::Integrator::kRk4;
    if (!fleet_path.empty()) {
      const scenario::Fleet fleet = scenario::load_fleet(fleet_path);
      const auto start = std::chrono::steady_clock::now();
      for (const scenario::FleetVehicle& v : fleet.vehicles) {
        pipeline.vehicle_id = v.id;
        ride(v.scenario, pipeline, options, out_dir + "/vehicles/" + std::to_string(v.id),
             "vehicle " + std::to_string(v.id));
      }
      std::printf("fleet %s: %zu vehicles in %.3f s wall\n", fleet.name.c_str(),
                  fleet.vehicles.size(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      return 0;
    }
    ride(scenario::load_scenario(scenario_path), pipeline, options, out_dir, "scenario");
    return 0;
  } catch (const leanguard::config::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "batch_runner: " << e.what() << '\n';
    return 1;
  }
}
