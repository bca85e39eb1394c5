leanguard_executable(risk_bench SOURCES risk_bench.cpp DEPS leanguard_risk)
target_compile_definitions(risk_bench PRIVATE LEANGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
