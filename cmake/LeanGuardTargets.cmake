# Project-wide target conventions: warnings on for our own code only (generated DDS code and
# third-party headers are compiled without them), errors when LEANGUARD_WERROR is on.
function(leanguard_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(LEANGUARD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Include layout: an include names where the code lives ("components/road/road.hpp",
# "sim/model/dip_model.hpp"), but a target sees only the folders of the libraries it links.
# Each target gets an include root of its own in the build tree, build/include/<target>, that
# holds symbolic links, at their repo-relative paths, to the source folders of that target only;
# a library exports its root PUBLIC (or INTERFACE), so the linker's dependency graph is also the
# include graph. An include of a library that is not linked does not compile.
function(leanguard_expose target scope)
  set(root ${CMAKE_BINARY_DIR}/include/${target})
  set(dirs "")
  foreach(source ${ARGN})
    if(NOT IS_ABSOLUTE ${source})
      set(source ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    endif()
    get_filename_component(dir ${source} DIRECTORY)
    list(APPEND dirs ${dir})
  endforeach()
  if(NOT dirs)
    list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  list(REMOVE_DUPLICATES dirs)
  foreach(dir ${dirs})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${dir})
    get_filename_component(parent ${root}/${rel} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    if(NOT EXISTS ${root}/${rel})
      file(CREATE_LINK ${dir} ${root}/${rel} SYMBOLIC)
    endif()
  endforeach()
  # The links exist in the build tree only; an installed library's headers are under
  # include/ at the same repo-relative paths (leanguard_install_library).
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${root}>)
  set_property(TARGET ${target} PROPERTY LEANGUARD_SOURCE_DIRS ${dirs})
endfunction()

# A library of the project: C++20, warnings, its own source folder(s) as its include root.
function(leanguard_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  leanguard_expose(${name} PUBLIC ${ARG_SOURCES})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  leanguard_warnings(${name})
endfunction()

# Headers only (the folder of the calling CMakeLists.txt), with what they include.
function(leanguard_header_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_library(${name} INTERFACE)
  leanguard_expose(${name} INTERFACE)
  target_link_libraries(${name} INTERFACE ${ARG_DEPS})
endfunction()

# Installs a library for find_package(LeanGuard) (cmake/LeanGuardInstall.cmake): the archive
# into lib/, exported as LeanGuard::<export_name>, and the headers of its source folders under
# include/ at their repo-relative paths, so that a consumer's
# #include "components/road/road.hpp" reads as it does inside the project.
function(leanguard_install_library target export_name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT LeanGuardTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  get_target_property(dirs ${target} LEANGUARD_SOURCE_DIRS)
  foreach(dir ${dirs})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${dir})
    file(GLOB_RECURSE headers RELATIVE ${dir} ${dir}/*.hpp ${dir}/*.h)
    foreach(header ${headers})
      get_filename_component(sub ${header} DIRECTORY)
      install(FILES ${dir}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${rel}/${sub})
    endforeach()
  endforeach()
endfunction()

function(leanguard_executable name)
  cmake_parse_arguments(ARG "" "OUTPUT_NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  leanguard_expose(${name} PRIVATE ${ARG_SOURCES})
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
  # Tests share their support headers across tests/ (tests/unit/risk/risk_test_support.hpp).
  set(root ${CMAKE_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${root})
  if(NOT EXISTS ${root}/tests)
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/tests ${root}/tests SYMBOLIC)
  endif()
  target_include_directories(${name} PRIVATE ${root})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  # Tests read the source tree's scenarios, configs and data at run time.
  target_compile_definitions(${name} PRIVATE LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  leanguard_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  leanguard_test_environment(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "unit;${ARG_LABELS}")
  set_property(GLOBAL APPEND PROPERTY LEANGUARD_UNIT_TEST_TARGETS ${name})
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
