# leanguard_arbiter: docs/model.md section 9 (warning zones) plus escalation, hysteresis, minimum
# on-time and input supervision, as a pure library on value types (no DDS, no clock reads:
# time is an argument), so that the node, the unit tests and the batch runner decide alike.
leanguard_library(leanguard_arbiter
  SOURCES arbiter.cpp arbiter_config.cpp
  PUBLIC_DEPS leanguard_fields leanguard_config
  PRIVATE_DEPS leanguard_vehicle)
