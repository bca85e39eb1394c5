leanguard_gtest(plant_tests
  SOURCES plant_core_test.cpp plant_config_test.cpp stepper_equivalence_test.cpp
          plant_runner_test.cpp
  DEPS leanguard_plant
  LABELS plant TIMEOUT 300)
