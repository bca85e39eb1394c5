# leanguard_warning_arbiter_wire: the node's conversions between the arbiter's values and the wire
# types (header-only, generated types only, no DDS runtime), shared with the batch deployment.
leanguard_header_library(leanguard_warning_arbiter_wire
  DEPS leanguard_arbiter leanguard_wire leanguard_idl)
# leanguard_warning_arbiter: the node's logic (validation, the arbiter's clock per timing mode,
# publish on change, heartbeats, provenance) on the wire types without the DDS runtime, so that
# the node main and the batch deployment publish alike.
leanguard_library(leanguard_warning_arbiter
  SOURCES warning_arbiter_core.cpp
  PUBLIC_DEPS leanguard_arbiter leanguard_warning_arbiter_wire leanguard_tracking leanguard_idl)
# warning_arbiter: the DDS recipe around leanguard_warning_arbiter.
leanguard_executable(warning_arbiter_node OUTPUT_NAME warning_arbiter
  SOURCES warning_arbiter_main.cpp latency_log.cpp DEPS leanguard_warning_arbiter leanguard_dds)
