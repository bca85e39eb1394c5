leanguard_executable(health_monitor SOURCES health_monitor_main.cpp DEPS leanguard_dds)
leanguard_executable(trace_merge SOURCES trace_merge_main.cpp DEPS leanguard_wire CLI11::CLI11)
