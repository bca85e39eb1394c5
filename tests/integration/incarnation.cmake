# Writer incarnations: the real nodes in realtime with the plant, a forged VehicleState (seq 1e9,
# the plant's own incarnation and another one) and a kill -9 and restart of the plant
# (incarnation_recovery.sh). Included by tests/integration/CMakeLists.txt.
leanguard_script_test(incarnation_recovery ${CMAKE_CURRENT_SOURCE_DIR}/incarnation_recovery.sh
  TIMEOUT 180 LABELS fault)
