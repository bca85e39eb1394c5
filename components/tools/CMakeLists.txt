leanguard_executable(health_monitor SOURCES health_monitor_main.cpp DEPS leanguard_dds)
leanguard_executable(trace_merge SOURCES trace_merge_main.cpp DEPS leanguard_wire CLI11::CLI11)
leanguard_executable(keep_all_profiles SOURCES keep_all_profiles_main.cpp
  DEPS tinyxml2::tinyxml2 CLI11::CLI11)
# replay: a recorded ride's VehicleStates on the domain (recorded_ride reads and checks the file).
leanguard_executable(replay SOURCES replay_main.cpp recorded_ride.cpp
  DEPS leanguard_dds leanguard_wire leanguard_tracking)
