leanguard_gtest(road_tests
  SOURCES geometry_test.cpp yaml_test.cpp opendrive_test.cpp map_matching_test.cpp horizon_test.cpp bad_input_test.cpp
  DEPS leanguard_road tinyxml2::tinyxml2)
target_compile_definitions(road_tests PRIVATE LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
