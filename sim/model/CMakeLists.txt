# leanguard_model: the DIP vehicle-rider model of MODEL.md sections 2-4 (pure C++ and Eigen).
leanguard_library(leanguard_model
  SOURCES vehicle_parameters.cpp vehicle_parameters_yaml.cpp tyre_force.cpp dip_model.cpp
  PUBLIC_DEPS leanguard_config Eigen3::Eigen)
