# leanguard_risk: MODEL.md sections 7-8 (admissible roll interval, preview) as a pure library.
leanguard_library(leanguard_risk
  SOURCES risk.cpp preview.cpp
  PUBLIC_DEPS leanguard_model Eigen3::Eigen)
