leanguard_gtest(model_parameters_tests SOURCES vehicle_parameters_test.cpp DEPS leanguard_model
  LABELS model)
leanguard_gtest(model_equations_tests SOURCES lagrangian_test.cpp DEPS leanguard_model
  LABELS model)
foreach(t model_parameters_tests model_equations_tests)
  target_compile_definitions(${t} PRIVATE LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
leanguard_gtest(model_linearization_tests SOURCES linearization_test.cpp DEPS leanguard_model
  LABELS model)
target_compile_definitions(model_linearization_tests PRIVATE
  LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
leanguard_gtest(model_steady_turn_tests SOURCES steady_turn_test.cpp DEPS leanguard_model
  LABELS model)
target_compile_definitions(model_steady_turn_tests PRIVATE
  LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
leanguard_gtest(model_tyre_tests SOURCES tyre_force_test.cpp DEPS leanguard_model LABELS model)
target_compile_definitions(model_tyre_tests PRIVATE
  LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
