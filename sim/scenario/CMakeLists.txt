# leanguard_scenario: scenario files and the simulated world stepped one output sample at a time
# (no DDS, no assistance), and fleets of them. Its trace rows are the wire's plant trace schema.
leanguard_library(leanguard_scenario
  SOURCES scenario.cpp scenario_stepper.cpp fleet.cpp
  PUBLIC_DEPS leanguard_rider leanguard_integrator leanguard_road leanguard_model leanguard_wire
    leanguard_config)
