leanguard_gtest(integrator_tests SOURCES integrator_test.cpp DEPS leanguard_integrator
  LABELS integrator)
