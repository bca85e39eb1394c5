# leanguard_scenario: scenario files and the in-process plant run (no DDS).
leanguard_library(leanguard_scenario
  SOURCES scenario.cpp batch_run.cpp scenario_stepper.cpp
  PUBLIC_DEPS leanguard_rider leanguard_integrator leanguard_road leanguard_model leanguard_config)
# leanguard_pipeline: the whole pipeline in-process (plant, road_map, risk_estimator and arbiter
# cores through the nodes' own wire conversions; no DDS runtime), for batch_runner. A library of
# its own because leanguard_plant depends on leanguard_scenario.
leanguard_library(leanguard_pipeline
  SOURCES pipeline.cpp
  PUBLIC_DEPS leanguard_scenario leanguard_plant leanguard_road_map leanguard_risk_estimator
    leanguard_arbiter leanguard_wire leanguard_idl)
target_compile_definitions(leanguard_pipeline PRIVATE
  LEANGUARD_SOURCE_CONFIG_DIR="${LEANGUARD_CONFIG_DIR}")
leanguard_executable(batch_runner
  SOURCES batch_runner_main.cpp
  DEPS leanguard_pipeline CLI11::CLI11)
