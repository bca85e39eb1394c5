# leanguard_plant: the plant node's pure logic (bus-sample validation, external rider
# overrides, lockstep gate, deadline schedule) and its node config; the simulation itself is
# leanguard_scenario's ScenarioStepper, shared with the batch runner.
leanguard_library(leanguard_plant
  SOURCES plant_core.cpp plant_config.cpp
  PUBLIC_DEPS leanguard_scenario leanguard_config CLI11::CLI11)

leanguard_executable(plant_node OUTPUT_NAME plant SOURCES plant_main.cpp
  DEPS leanguard_plant leanguard_dds)
