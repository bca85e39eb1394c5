# road_map node: the real executable against a driver that knows the road (lockstep QoS), and
# the bad-config exits. Included by tests/integration/CMakeLists.txt.
leanguard_executable(road_map_driver SOURCES ${CMAKE_CURRENT_LIST_DIR}/tools/road_map_driver_main.cpp
  DEPS leanguard_driver_support)
leanguard_script_test(road_map_node ${CMAKE_CURRENT_SOURCE_DIR}/road_map_node.sh TIMEOUT 180)
