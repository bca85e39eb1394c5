leanguard_gtest(integrator_tests SOURCES integrator_test.cpp DEPS leanguard_integrator
  LABELS integrator)
target_compile_definitions(integrator_tests PRIVATE
  LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
