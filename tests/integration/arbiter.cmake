# warning_arbiter node: the real executable against a driver that publishes RiskAssessments
# for two vehicles (lockstep and realtime QoS), and the bad-config exits. Included by
# tests/integration/CMakeLists.txt.
leanguard_executable(arbiter_driver SOURCES ${CMAKE_CURRENT_LIST_DIR}/tools/arbiter_driver_main.cpp
  DEPS leanguard_driver_support leanguard_arbiter leanguard_warning_arbiter_wire)
leanguard_script_test(warning_arbiter_node ${CMAKE_CURRENT_SOURCE_DIR}/warning_arbiter_node.sh TIMEOUT 180)
