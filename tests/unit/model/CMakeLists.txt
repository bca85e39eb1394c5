leanguard_gtest(model_parameters_tests SOURCES vehicle_parameters_test.cpp DEPS leanguard_model
  LABELS model)
leanguard_gtest(model_equations_tests SOURCES lagrangian_test.cpp DEPS leanguard_model
  LABELS model)
leanguard_gtest(model_linearization_tests SOURCES linearization_test.cpp DEPS leanguard_model
  LABELS model)
leanguard_gtest(model_steady_turn_tests SOURCES steady_turn_test.cpp DEPS leanguard_model
  LABELS model)
leanguard_gtest(model_tyre_tests SOURCES tyre_force_test.cpp DEPS leanguard_model LABELS model)
