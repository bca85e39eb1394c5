# warning_arbiter: thin DDS wrapper around leanguard_arbiter (components/arbiter).
leanguard_executable(warning_arbiter_node OUTPUT_NAME warning_arbiter
  SOURCES warning_arbiter_main.cpp latency_log.cpp DEPS leanguard_arbiter leanguard_dds)
