leanguard_gtest(model_parameters_tests SOURCES vehicle_parameters_test.cpp DEPS leanguard_model
  LABELS model)
target_compile_definitions(model_parameters_tests PRIVATE
  LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
