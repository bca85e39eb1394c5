# leanguard_scenario: scenario files and the in-process batch run (no DDS); batch_runner.
leanguard_library(leanguard_scenario
  SOURCES scenario.cpp batch_run.cpp scenario_stepper.cpp
  PUBLIC_DEPS leanguard_rider leanguard_integrator leanguard_road leanguard_model leanguard_config)
leanguard_executable(batch_runner
  SOURCES batch_runner_main.cpp
  DEPS leanguard_scenario CLI11::CLI11)
