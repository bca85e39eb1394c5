leanguard_gtest(risk_estimator_tests
  SOURCES risk_estimator_core_test.cpp risk_estimator_config_test.cpp
  DEPS leanguard_risk_estimator leanguard_road)
target_compile_definitions(risk_estimator_tests PRIVATE
  LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
