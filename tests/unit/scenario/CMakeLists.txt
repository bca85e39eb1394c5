leanguard_gtest(scenario_tests
  SOURCES steady_turn_test.cpp scenario_file_test.cpp
  DEPS leanguard_scenario
  LABELS scenario TIMEOUT 600)
target_compile_definitions(scenario_tests PRIVATE LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
