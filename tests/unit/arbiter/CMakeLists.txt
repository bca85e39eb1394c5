leanguard_gtest(arbiter_tests
  SOURCES arbiter_test.cpp arbiter_config_test.cpp arbiter_ride_test.cpp
  DEPS leanguard_arbiter)
target_compile_definitions(arbiter_tests PRIVATE LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
