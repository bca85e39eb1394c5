# Batch runner end to end (launch_scripts/run_batch.sh): trace header and rows, events, bad input.
leanguard_script_test(batch_runner ${CMAKE_CURRENT_SOURCE_DIR}/batch_e2e.sh TIMEOUT 300)
