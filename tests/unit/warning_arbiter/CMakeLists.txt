# The warning_arbiter node's core: publish on change, lockstep publication, heartbeats,
# supervision, provenance, dropped samples.
leanguard_gtest(warning_arbiter_tests
  SOURCES warning_arbiter_core_test.cpp
  DEPS leanguard_warning_arbiter
  LABELS arbiter)
