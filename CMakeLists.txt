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

# Where nodes find config/ when no path is given: the source tree's config folder.
set(LEANGUARD_CONFIG_DIR ${CMAKE_SOURCE_DIR}/config)

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(sim)
add_subdirectory(harness)

if(LEANGUARD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
