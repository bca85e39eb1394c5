# What `cmake --install` puts in place and CPack packs into the .deb (docs/install.md):
#   bin/                     the nodes and tools
#   lib/, include/           LeanGuard::idl, ::road, ::risk, ::arbiter, ::vehicle and the
#                            libraries they link (::config, ::fields), headers at their
#                            repo-relative paths
#   lib/cmake/LeanGuard/     LeanGuardConfig.cmake for find_package(LeanGuard)
#   share/leanguard/         the shipped configs (config/ of the source tree), where an
#                            installed binary finds them (components/common/config/config_dir.hpp)
#   share/leanguard/ros2/    the ROS 2 interface package leanguard_msgs (idl/ros2_package.py)
# Included by the top CMakeLists.txt once every target exists.
include(CMakePackageConfigHelpers)

# The processes of the product and the simulated world, and their tools; not the tests' helpers
# nor the benchmarks.
install(TARGETS
    road_map_node risk_estimator_node warning_arbiter_node recorder leanguard_echo
    health_monitor trace_merge keep_all_profiles road_tool replay
    plant_node batch_runner scenario_info score
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The libraries a consumer links, under the names of issue 15, and what they link in turn:
# static archives carry their dependencies into the consumer's link, so those are exported too.
leanguard_install_library(leanguard_road road)
leanguard_install_library(leanguard_risk risk)
leanguard_install_library(leanguard_arbiter arbiter)
leanguard_install_library(leanguard_vehicle vehicle)
leanguard_install_library(leanguard_config config)
leanguard_install_library(leanguard_fields fields)
set_target_properties(leanguard_idl PROPERTIES EXPORT_NAME idl)
# Not SYSTEM here: a consumer sees every imported target's headers as system headers already.
target_include_directories(leanguard_idl INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS leanguard_idl EXPORT LeanGuardTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${LEANGUARD_IDL_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/leanguard_idl)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${LEANGUARD_INSTALL_CONFIG_DIR})
install(DIRECTORY ${LEANGUARD_ROS2_ROOT}/leanguard_msgs DESTINATION ${LEANGUARD_INSTALL_CONFIG_DIR}/ros2)

set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/LeanGuard)
install(EXPORT LeanGuardTargets NAMESPACE LeanGuard:: DESTINATION ${package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/LeanGuardConfig.cmake.in
  ${PROJECT_BINARY_DIR}/LeanGuardConfig.cmake
  INSTALL_DESTINATION ${package_dir}
  PATH_VARS LEANGUARD_INSTALL_CONFIG_DIR)
# 0.x: a new minor version may change the API, so only the same minor one is accepted.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/LeanGuardConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/LeanGuardConfig.cmake
              ${PROJECT_BINARY_DIR}/LeanGuardConfigVersion.cmake
  DESTINATION ${package_dir})

# `cpack -G DEB` in the build folder: one package with all of the above under /usr. Runtime
# dependencies come from dpkg-shlibdeps; the -dev packages that LeanGuardConfig.cmake finds are
# only recommended, since running the nodes does not need them.
# `cmake --install` and cpack package the build as it is, and never rebuild it first (cpack's
# preinstall step would otherwise build every target: behind a test, a rebuild of the tree
# under the other tests' feet).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY TRUE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME leanguard)
set(CPACK_PACKAGE_VENDOR LeanGuard)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "LeanGuard rider-assistance middleware for powered two-wheelers")
set(CPACK_PACKAGE_CONTACT "LeanGuard maintainers <leanguard@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
  "libfastrtps-dev, libfastcdr-dev, libeigen3-dev, libyaml-cpp-dev, libtinyxml2-dev")
include(CPack)
