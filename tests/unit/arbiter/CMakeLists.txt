leanguard_gtest(arbiter_tests
  SOURCES arbiter_test.cpp arbiter_config_test.cpp arbiter_ride_test.cpp
  DEPS leanguard_arbiter)
