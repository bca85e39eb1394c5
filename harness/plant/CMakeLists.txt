# leanguard_plant: the plant node's pure logic (bus-sample validation, external rider
# overrides, lockstep gate, deadline schedule), its two timing loops (plant_runner: the bus and
# the clock behind an interface, so tests drive them), its node config and its wire conversions
# (plant_wire: generated types only, no DDS runtime, so the batch runner converts alike); the
# simulation itself is leanguard_scenario's ScenarioStepper, shared with the batch runner.
leanguard_library(leanguard_plant
  SOURCES plant_core.cpp plant_runner.cpp plant_config.cpp plant_wire.cpp
  PUBLIC_DEPS leanguard_scenario leanguard_health leanguard_tracking leanguard_fields leanguard_wire
    leanguard_config leanguard_idl CLI11::CLI11)

# The node: the runner over DDS and CLOCK_MONOTONIC (plant_node_io), and the recipe (plant_main).
leanguard_executable(plant_node OUTPUT_NAME plant SOURCES plant_main.cpp plant_node_io.cpp
  DEPS leanguard_plant leanguard_dds)
