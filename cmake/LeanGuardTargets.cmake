# Project-wide target conventions: warnings on for our own code only (generated DDS code and
# third-party headers are compiled without them), errors when LEANGUARD_WERROR is on.
function(leanguard_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(LEANGUARD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A library of the project: C++20, warnings, one include root for the whole tree so that an
# include names where the code lives: "components/road/road.hpp", "sim/model/dip_model.hpp".
function(leanguard_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  leanguard_warnings(${name})
endfunction()

function(leanguard_executable name)
  cmake_parse_arguments(ARG "" "OUTPUT_NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  if(ARG_OUTPUT_NAME)
    set_target_properties(${name} PROPERTIES OUTPUT_NAME ${ARG_OUTPUT_NAME})
  endif()
  leanguard_warnings(${name})
endfunction()

# Every test that touches DDS gets a domain id of its own (LEANGUARD_DOMAIN), handed out in
# order, so that `ctest -j` runs cannot cross-talk. Fast DDS computes ports from the domain id;
# ids above 232 overflow the port range, hence the hard stop.
set_property(GLOBAL PROPERTY LEANGUARD_NEXT_DOMAIN 20)
function(leanguard_next_domain out_var)
  get_property(domain GLOBAL PROPERTY LEANGUARD_NEXT_DOMAIN)
  if(domain GREATER 232)
    message(FATAL_ERROR "Out of DDS domain ids for tests (Fast DDS allows 0-232)")
  endif()
  math(EXPR next "${domain} + 1")
  set_property(GLOBAL PROPERTY LEANGUARD_NEXT_DOMAIN ${next})
  set(${out_var} ${domain} PARENT_SCOPE)
endfunction()

# Environment every test runs in: its own domain, the project's profiles, no stray
# DEFAULT_FASTRTPS_PROFILES.xml from the working directory.
function(leanguard_test_environment test_name)
  leanguard_next_domain(domain)
  set_tests_properties(${test_name} PROPERTIES ENVIRONMENT
    "LEANGUARD_DOMAIN=${domain};SKIP_DEFAULT_XML_FILE=1;LEANGUARD_CONFIG_DIR=${LEANGUARD_CONFIG_DIR};LEANGUARD_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};LEANGUARD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# A GoogleTest binary registered as one ctest test (one domain per binary).
function(leanguard_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  leanguard_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  leanguard_test_environment(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "unit;${ARG_LABELS}")
endfunction()

# A shell-driven integration test: runs the real executables through launch_scripts.
function(leanguard_script_test name script)
  cmake_parse_arguments(ARG "" "TIMEOUT" "ARGS;LABELS" ${ARGN})
  add_test(NAME ${name} COMMAND bash ${script} ${ARG_ARGS})
  leanguard_test_environment(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "integration;${ARG_LABELS}"
    SKIP_RETURN_CODE 77)
endfunction()
