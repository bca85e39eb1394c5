# replay (components/tools/replay_main.cpp): a recorded ride through fresh nodes gives the live
# run's assessments and warnings; realtime pace; bad files; participant names. Included by
# tests/integration/CMakeLists.txt.
leanguard_script_test(replay ${CMAKE_CURRENT_SOURCE_DIR}/replay.sh TIMEOUT 300)
