# The effectiveness score's library (harness/score): suite reading, ride generation against
# closed forms, metrics and classification on hand-built runs.
leanguard_gtest(score_tests
  SOURCES suite_test.cpp metrics_test.cpp report_test.cpp
  DEPS leanguard_score
  LABELS score TIMEOUT 300)
