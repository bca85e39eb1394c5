# The launch scripts' helpers: scenario_info (the scenario loader's reading, key=value) and
# keep_all_profiles (the recorder's KEEP_ALL copy of the reader profiles). Included by
# tests/integration/CMakeLists.txt.
leanguard_script_test(launch_tools ${CMAKE_CURRENT_SOURCE_DIR}/launch_tools.sh TIMEOUT 60)
