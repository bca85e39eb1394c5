# leanguard_model: the DIP vehicle-rider model of docs/model.md sections 2-4 (pure C++ and Eigen).
leanguard_library(leanguard_model
  SOURCES tyre_force.cpp dip_model.cpp
  PUBLIC_DEPS leanguard_vehicle Eigen3::Eigen)
