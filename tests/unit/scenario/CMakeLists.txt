leanguard_gtest(scenario_tests
  SOURCES steady_turn_test.cpp scenario_file_test.cpp start_of_ride_test.cpp fleet_test.cpp
    rider_advice_test.cpp
  DEPS leanguard_batch
  LABELS scenario TIMEOUT 600)

# The batch runner's whole pipeline in-process (harness/batch/pipeline.hpp).
leanguard_gtest(scenario_pipeline_tests
  SOURCES pipeline_test.cpp
  DEPS leanguard_batch
  LABELS scenario TIMEOUT 600)

# Grip: loss-of-grip moments against closed-form predictions (wet patch, speed ramp).
leanguard_gtest(scenario_grip_tests
  SOURCES grip_test.cpp
  DEPS leanguard_batch
  LABELS scenario TIMEOUT 600)
