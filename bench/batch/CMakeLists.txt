# Batch real-time factor: CVODE vs the RK4 baseline on the default 60 s scenario.
leanguard_executable(batch_bench SOURCES batch_bench.cpp DEPS leanguard_batch)
target_compile_definitions(batch_bench PRIVATE LEANGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
