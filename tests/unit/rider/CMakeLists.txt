leanguard_gtest(rider_tests
  SOURCES stability_test.cpp roll_step_test.cpp integrator_hold_test.cpp
  DEPS leanguard_rider leanguard_integrator
  LABELS rider)
