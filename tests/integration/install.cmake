# cmake --install, find_package(LeanGuard) from a consumer project, the installed nodes' config
# lookup and the .deb (docs/install.md). Included by tests/integration/CMakeLists.txt.
leanguard_script_test(install_consumer ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh
  ARGS ${CMAKE_BINARY_DIR} TIMEOUT 600)
