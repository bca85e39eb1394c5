# LeanGuard: rider-assistance middleware for powered two-wheelers.
# Layout (fixed by the product design): idl/ (the wire contract), components/ (the product: pure
# libraries plus one thin node main per process), sim/ (the simulated world), harness/ (what runs
# the simulated world: the plant node, the in-process batch, the score), config/, launch_scripts/,
# tests/, bench/, docs/. Libraries stack: idl and common at the bottom; vehicle, wire, road, risk
# and arbiter on them; the node libraries and the tools on the component libraries; sim/ on
# vehicle, road and wire; harness/ on top of both sim/ and the node libraries. components/ never
# includes sim/ or harness/, sim/ never includes a node folder or harness/. The build enforces it
# (cmake/LeanGuardTargets.cmake: a target sees only the headers of what it links) and
# launch_scripts/lint_layers.sh holds the table of allowed edges.
cmake_minimum_required(VERSION 3.22)
project(leanguard VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(LEANGUARD_WERROR "Treat compiler warnings in project code as errors" ON)
option(LEANGUARD_BUILD_TESTS "Build the test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(LeanGuardTargets)
include(LeanGuardSanitizers)
include(LeanGuardIdl)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

# The shipped configs (config/) are installed as share/leanguard, and a binary finds them from
# its own folder (components/common/config/config_dir.hpp): LEANGUARD_CONFIG_DIR_FROM_BIN is that
# folder relative to bin/, "../share/leanguard" by default. The build tree gets the same layout
# through a link <build>/share/leanguard -> config/, which is how (and the only way) a binary
# running from a build reads the source tree.
include(GNUInstallDirs)
set(LEANGUARD_INSTALL_CONFIG_DIR ${CMAKE_INSTALL_DATADIR}/leanguard)
file(RELATIVE_PATH LEANGUARD_CONFIG_DIR_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/leanguard)
cmake_path(APPEND CMAKE_RUNTIME_OUTPUT_DIRECTORY ${LEANGUARD_CONFIG_DIR_FROM_BIN}
           OUTPUT_VARIABLE build_config_link)
cmake_path(NORMAL_PATH build_config_link)
if(NOT IS_SYMLINK ${build_config_link})
  get_filename_component(parent ${build_config_link} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/config ${build_config_link} SYMBOLIC)
endif()
# The tests name the source tree's configs explicitly (LEANGUARD_CONFIG_DIR in their
# environment, cmake/LeanGuardTargets.cmake).
set(LEANGUARD_CONFIG_DIR ${CMAKE_SOURCE_DIR}/config)

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(sim)
add_subdirectory(harness)
include(LeanGuardInstall)

if(LEANGUARD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
