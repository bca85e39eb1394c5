leanguard_gtest(road_tests
  SOURCES geometry_test.cpp yaml_test.cpp
  DEPS leanguard_road)
target_compile_definitions(road_tests PRIVATE LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
