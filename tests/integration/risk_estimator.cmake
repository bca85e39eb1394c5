# risk_estimator node: the real executable against a driver that plays plant and road_map
# (lockstep QoS) and checks every assessment against the risk library, and the bad-config exits.
# Included by tests/integration/CMakeLists.txt.
leanguard_executable(risk_estimator_driver
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/tools/risk_estimator_driver_main.cpp
  DEPS leanguard_dds leanguard_road leanguard_risk leanguard_arbiter leanguard_risk_estimator)
leanguard_script_test(risk_estimator_node ${CMAKE_CURRENT_SOURCE_DIR}/risk_estimator_node.sh TIMEOUT 180)
