leanguard_gtest(scenario_tests
  SOURCES steady_turn_test.cpp scenario_file_test.cpp start_of_ride_test.cpp
    rider_advice_test.cpp
  DEPS leanguard_scenario
  LABELS scenario TIMEOUT 600)
target_compile_definitions(scenario_tests PRIVATE LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The batch runner's whole pipeline in-process (sim/scenario/pipeline.hpp).
leanguard_gtest(scenario_pipeline_tests
  SOURCES pipeline_test.cpp
  DEPS leanguard_pipeline
  LABELS scenario TIMEOUT 600)
target_compile_definitions(scenario_pipeline_tests PRIVATE
  LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Grip: loss-of-grip moments against closed-form predictions (wet patch, speed ramp).
leanguard_gtest(scenario_grip_tests
  SOURCES grip_test.cpp
  DEPS leanguard_scenario
  LABELS scenario TIMEOUT 600)
target_compile_definitions(scenario_grip_tests PRIVATE LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
