# The effectiveness score through launch_scripts/score.sh: the reduced suite (config/score/ci.yaml)
# against its floors, the output files, a replayed ride, and bad suites, floors and flags.
# Included by tests/integration/CMakeLists.txt.
leanguard_script_test(score_ci ${CMAKE_CURRENT_SOURCE_DIR}/score_ci.sh TIMEOUT 900 LABELS score)
