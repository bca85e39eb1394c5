# Test-only executables, driven by the integration scripts.
leanguard_executable(state_sender SOURCES state_sender_main.cpp DEPS leanguard_dds)
leanguard_executable(state_receiver SOURCES state_receiver_main.cpp DEPS leanguard_dds)
leanguard_executable(recorded_states_check SOURCES recorded_states_check_main.cpp DEPS leanguard_idl)
