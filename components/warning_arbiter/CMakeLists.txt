# leanguard_warning_arbiter_wire: the node's conversions between the arbiter's values and the wire
# types (header-only, generated types only, no DDS runtime), shared with the batch deployment.
leanguard_header_library(leanguard_warning_arbiter_wire
  DEPS leanguard_arbiter leanguard_wire leanguard_idl)
# warning_arbiter: thin DDS wrapper around leanguard_arbiter (components/arbiter).
leanguard_executable(warning_arbiter_node OUTPUT_NAME warning_arbiter
  SOURCES warning_arbiter_main.cpp latency_log.cpp DEPS leanguard_arbiter leanguard_warning_arbiter_wire leanguard_dds)
