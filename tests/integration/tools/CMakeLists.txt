# Test-only executables, driven by the integration scripts.
leanguard_executable(state_sender SOURCES state_sender_main.cpp DEPS leanguard_dds leanguard_fields)
leanguard_executable(state_receiver SOURCES state_receiver_main.cpp DEPS leanguard_dds leanguard_fields)
leanguard_executable(recorded_states_check SOURCES recorded_states_check_main.cpp
  DEPS leanguard_wire)
# What the node drivers share (health after a run, waits, percentiles, the road's horizon on
# the wire).
leanguard_library(leanguard_driver_support SOURCES driver_support.cpp
  PUBLIC_DEPS leanguard_dds leanguard_road leanguard_wire
  PRIVATE_DEPS leanguard_road_map)
# The fault tests' display and forger (incarnation_recovery.sh).
leanguard_executable(warning_watch SOURCES warning_watch_main.cpp DEPS leanguard_dds)
leanguard_executable(state_forger SOURCES state_forger_main.cpp DEPS leanguard_dds)
# The names discovery shows (tests/integration/replay.sh).
leanguard_executable(participant_names SOURCES participant_names_main.cpp DEPS leanguard_dds)
# A ROS 2 subscriber's view of the bus in plain Fast DDS, ROS names spelled by hand
# (tests/integration/ros2_naming.sh): no LeanGuard DDS layer, only the generated types.
leanguard_executable(ros_name_subscriber SOURCES ros_name_subscriber_main.cpp DEPS leanguard_idl)
# The delayed link of impaired_network.sh on kernels without netem: a TAP pair it carries frames
# between (Linux only, no library).
add_executable(tap_wire tap_wire.c)
set_target_properties(tap_wire PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
leanguard_warnings(tap_wire)
