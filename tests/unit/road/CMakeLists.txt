leanguard_gtest(road_tests
  SOURCES geometry_test.cpp yaml_test.cpp opendrive_test.cpp map_matching_test.cpp
          horizon_test.cpp bad_input_test.cpp irregular_test.cpp
          lane_geometry_test.cpp route_test.cpp reversal_test.cpp
  DEPS leanguard_road tinyxml2::tinyxml2)

# Bad input through the real executables: exit code 2, file and line named.
add_test(NAME road_tool_bad_input
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:road_tool>
          -DDATA=${PROJECT_SOURCE_DIR}/tests/data/bad_roads
          -DIRREGULAR=${PROJECT_SOURCE_DIR}/tests/data/opendrive_irregular
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}
          -DROAD_MAP=$<TARGET_FILE:road_map_node>
          -DGOOD=${PROJECT_SOURCE_DIR}/config/roads/mountain_pass.yaml
          -DMAP=${PROJECT_SOURCE_DIR}/config/maps/fabriksgatan.xodr
          -P ${CMAKE_CURRENT_SOURCE_DIR}/road_tool_exit_codes.cmake)
set_tests_properties(road_tool_bad_input PROPERTIES LABELS "unit" TIMEOUT 60)
