# Writer incarnations: the real nodes in realtime with the plant, a forged VehicleState (seq 1e9,
# the plant's own incarnation and another one) and a kill -9 and restart of the plant
# (incarnation_recovery.sh). Included by tests/integration/CMakeLists.txt.
leanguard_script_test(incarnation_recovery ${CMAKE_CURRENT_SOURCE_DIR}/incarnation_recovery.sh
  TIMEOUT 180 LABELS fault)

# kill -9 of road_map, risk_estimator and warning_arbiter in turn, each followed by a new
# process: the display knows within 3 deadlines, available again within 1 s of the restart,
# the others unharmed, and the arbiter's supervision names a node killed for good
# (node_restart.sh), on the default profile.
leanguard_script_test(node_restart ${CMAKE_CURRENT_SOURCE_DIR}/node_restart.sh
  TIMEOUT 180 LABELS fault)

# launch_scripts/run_scenario.sh when road_map, then the plant, is killed mid-run: the death
# reported at once with its signal, the run stopped, the summary still written, no process and
# no shared-memory file of its domain left (run_scenario_faults.sh).
leanguard_script_test(run_scenario_faults ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario_faults.sh
  TIMEOUT 120 LABELS fault)

# The realtime plant stopped for 0.5 s (SIGSTOP) and continued: it publishes the present, not a
# burst of the periods it missed, and no consumer drops a state for a full buffer (plant_stall.sh).
leanguard_script_test(plant_stall ${CMAKE_CURRENT_SOURCE_DIR}/plant_stall.sh
  TIMEOUT 120 LABELS fault)
