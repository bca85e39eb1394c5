# End-to-end latency: LeanGuard's four processes against the same hops in bare Fast DDS.
leanguard_executable(bare_chain SOURCES bare_chain_main.cpp DEPS leanguard_idl fastrtps)
# bench/latency/latency_bench.sh runs it (docs/latency.md). Its smoke test runs one 3 s pair
# and checks what was produced, never how fast (benchmarks do not assert times).
if(LEANGUARD_BUILD_TESTS)
  leanguard_script_test(latency_bench_smoke ${CMAKE_CURRENT_SOURCE_DIR}/latency_bench_smoke.sh
    TIMEOUT 180 LABELS bench)
  set_tests_properties(latency_bench_smoke PROPERTIES RUN_SERIAL TRUE)
endif()
