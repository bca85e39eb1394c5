# The freshness rule (writer incarnation and seq) and the bounded vehicle table the node cores
# share; lockstep's gate.
leanguard_gtest(tracking_tests
  SOURCES source_freshness_test.cpp vehicle_table_test.cpp lockstep_gate_test.cpp
  DEPS leanguard_tracking)
