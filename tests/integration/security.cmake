# The secure deployment (DDS Security): credentials from launch_scripts/make_certs.sh, the
# pipeline under run_scenario.sh --secure against the batch runner, a participant without
# credentials, and a certified one without a grant (security.sh). Included by
# tests/integration/CMakeLists.txt.
leanguard_script_test(security ${CMAKE_CURRENT_SOURCE_DIR}/security.sh TIMEOUT 180 LABELS security)
