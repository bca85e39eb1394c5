# The in-process deployment, above both the simulated world and the node libraries: the plant-only
# batch run (run_scenario), and the whole pipeline in one process (the plant, road_map,
# risk_estimator and warning_arbiter cores through the nodes' own wire conversions; no DDS
# runtime) that batch_runner writes as trace.csv.
leanguard_library(leanguard_batch
  SOURCES batch_run.cpp pipeline.cpp
  PUBLIC_DEPS leanguard_scenario leanguard_plant leanguard_road_map leanguard_risk_estimator
    leanguard_arbiter leanguard_warning_arbiter leanguard_wire leanguard_idl)
leanguard_executable(batch_runner
  SOURCES batch_runner_main.cpp
  DEPS leanguard_batch CLI11::CLI11)
# scenario_info: a scenario's resolved files and settings for the launch scripts (the loader's
# own reading, instead of a script parsing YAML).
leanguard_executable(scenario_info
  SOURCES scenario_info_main.cpp
  DEPS leanguard_scenario CLI11::CLI11)
# fleet_info: a fleet's vehicles and the road_map and risk_estimator shards that serve them, for
# the launch scripts.
leanguard_executable(fleet_info
  SOURCES fleet_info_main.cpp
  DEPS leanguard_scenario leanguard_config CLI11::CLI11)
