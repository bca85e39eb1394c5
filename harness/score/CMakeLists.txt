# leanguard_score: the effectiveness score (docs/score.md): suite YAML -> generated rides (road
# and scenario YAML) -> per-run metrics -> the score, its targets and floors, the report files.
leanguard_library(leanguard_score
  SOURCES suite.cpp rides.cpp metrics.cpp report.cpp
  PUBLIC_DEPS leanguard_config leanguard_risk leanguard_road leanguard_vehicle)
# The score binary runs the rides through the in-process pipeline on --jobs threads.
leanguard_executable(score
  SOURCES score_main.cpp
  DEPS leanguard_score leanguard_batch leanguard_arbiter CLI11::CLI11 Threads::Threads)
