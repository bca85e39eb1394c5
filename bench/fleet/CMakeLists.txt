# Fleet: many vehicles on one host, road_map and risk_estimator sharded by vehicle
# (bench/fleet/fleet_bench.sh, docs/performance.md "Fleet"). Its smoke test runs a four-vehicle
# fleet and checks what was produced, never how fast.
if(LEANGUARD_BUILD_TESTS)
  leanguard_script_test(fleet_bench_smoke ${CMAKE_CURRENT_SOURCE_DIR}/fleet_bench_smoke.sh
    TIMEOUT 180 LABELS bench)
endif()
