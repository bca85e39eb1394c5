# plant node: the real executable against a stand-in for the rest of the pipeline (answers
# every state with a warning of the same seq, records the states), compared with the batch
# runner; realtime pacing, lockstep timeout, bad input, SIGTERM. Included by
# tests/integration/CMakeLists.txt.
leanguard_executable(plant_driver SOURCES ${CMAKE_CURRENT_LIST_DIR}/tools/plant_driver_main.cpp
  DEPS leanguard_dds leanguard_wire)
leanguard_script_test(plant_node ${CMAKE_CURRENT_SOURCE_DIR}/plant_node.sh TIMEOUT 300)
# Its realtime check counts best-effort samples at 200 Hz: alone, so that a neighbour test's load
# on the 2 cores does not decide how many arrive.
set_tests_properties(plant_node PROPERTIES RUN_SERIAL TRUE)

# An external rider (RiderCommand from another process) against the lockstep plant: the override
# followed while fresh, the virtual rider back after valid_for_s, other vehicles untouched.
leanguard_executable(plant_override_check
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/tools/plant_override_check_main.cpp
  DEPS leanguard_scenario CLI11::CLI11)
leanguard_script_test(plant_override ${CMAKE_CURRENT_SOURCE_DIR}/plant_override.sh TIMEOUT 300)
