# The whole pipeline through launch_scripts/run_scenario.sh (road_map, risk_estimator,
# warning_arbiter, recorder, plant as separate processes; trace_merge): end to end in lockstep
# and realtime, determinism against the batch runner for every shipped scenario, warnings
# against the plant's ground truth, fleets. Included by tests/integration/CMakeLists.txt.
leanguard_script_test(scenario_e2e ${CMAKE_CURRENT_SOURCE_DIR}/scenario_e2e.sh TIMEOUT 240)
leanguard_script_test(scenario_determinism ${CMAKE_CURRENT_SOURCE_DIR}/scenario_determinism.sh TIMEOUT 300)
leanguard_script_test(scenario_warnings ${CMAKE_CURRENT_SOURCE_DIR}/scenario_warnings.sh TIMEOUT 240)
set_tests_properties(scenario_e2e PROPERTIES RUN_SERIAL TRUE)  # realtime: < 1 % missing on 2 cores
leanguard_script_test(network_rides ${CMAKE_CURRENT_SOURCE_DIR}/network_rides.sh TIMEOUT 120)
leanguard_script_test(sharded_estimators ${CMAKE_CURRENT_SOURCE_DIR}/sharded_estimators.sh TIMEOUT 300)
leanguard_script_test(fleet_rides ${CMAKE_CURRENT_SOURCE_DIR}/fleet_rides.sh TIMEOUT 240)
