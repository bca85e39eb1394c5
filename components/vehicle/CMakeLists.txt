# leanguard_vehicle: the vehicle-rider parameters, their YAML files with located errors, and the
# physics constants and modelling choices that the simulated world (sim/model) and the risk
# function (components/risk) share. Pure C++, no DDS, no simulation.
leanguard_library(leanguard_vehicle
  SOURCES vehicle_parameters.cpp vehicle_parameters_yaml.cpp
  PUBLIC_DEPS leanguard_config)
