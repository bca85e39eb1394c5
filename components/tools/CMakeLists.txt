leanguard_executable(health_monitor SOURCES health_monitor_main.cpp DEPS leanguard_dds)
leanguard_executable(trace_merge SOURCES trace_merge_main.cpp DEPS leanguard_wire CLI11::CLI11)
leanguard_executable(keep_all_profiles SOURCES keep_all_profiles_main.cpp
  DEPS tinyxml2::tinyxml2 CLI11::CLI11)
# replay: a recorded ride's VehicleStates on the domain; leanguard_recorded_ride reads and checks
# the file (no DDS).
leanguard_library(leanguard_recorded_ride SOURCES recorded_ride.cpp PUBLIC_DEPS leanguard_wire)
leanguard_executable(replay SOURCES replay_main.cpp
  DEPS leanguard_recorded_ride leanguard_dds leanguard_tracking)
