# leanguard_rider: the virtual rider of docs/model.md section 6 on the true road (pure, no DDS).
leanguard_library(leanguard_rider
  SOURCES profile.cpp rider_parameters.cpp lane_tracking.cpp virtual_rider.cpp
  PUBLIC_DEPS leanguard_model leanguard_road leanguard_config)
