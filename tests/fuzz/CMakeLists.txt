# libFuzzer targets (docs/testing.md, "Fuzzing"), built only with LEANGUARD_FUZZ (clang), into
# <build>/fuzz/. launch_scripts/fuzz.sh runs each for a bounded time from its seeds
# (targets.txt); ctest -L fuzz replays every seed once, the regression inputs of fixed findings
# among them.
set(fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)

# targets.txt: one line per target, its name then the repository folders of its seeds.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt manifest REGEX "^[a-z]")
set(manifest_names "")
foreach(line ${manifest})
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(POP_FRONT fields name)
  list(APPEND manifest_names ${name})
  set(seeds_${name} "")
  foreach(folder ${fields})
    list(APPEND seeds_${name} ${PROJECT_SOURCE_DIR}/${folder})
  endforeach()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    list(PREPEND seeds_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endforeach()

function(leanguard_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  string(REGEX REPLACE "_fuzz$" "" short ${name})
  if(NOT short IN_LIST manifest_names)
    message(FATAL_ERROR "tests/fuzz/targets.txt has no line for ${short}")
  endif()
  leanguard_executable(${name} SOURCES ${name}.cpp DEPS ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE LEANGUARD_FUZZ_CONFIG_DIR="${LEANGUARD_CONFIG_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${fuzz_dir})
  add_test(NAME ${name}_seeds COMMAND ${name} -runs=0 ${seeds_${short}})
  set_tests_properties(${name}_seeds PROPERTIES LABELS "fuzz" TIMEOUT 120
    WORKING_DIRECTORY ${fuzz_dir})
  set_property(GLOBAL APPEND PROPERTY LEANGUARD_FUZZ_TARGETS ${short})
endfunction()

leanguard_fuzz_target(road_yaml_fuzz DEPS leanguard_road)
leanguard_fuzz_target(vehicle_yaml_fuzz DEPS leanguard_vehicle)
leanguard_fuzz_target(rider_yaml_fuzz DEPS leanguard_rider)
leanguard_fuzz_target(scenario_yaml_fuzz DEPS leanguard_scenario)
leanguard_fuzz_target(fleet_yaml_fuzz DEPS leanguard_scenario)
leanguard_fuzz_target(node_config_fuzz
  DEPS leanguard_road_map leanguard_risk_estimator leanguard_arbiter leanguard_plant)
leanguard_fuzz_target(opendrive_fuzz DEPS leanguard_road)
leanguard_fuzz_target(dds_profile_fuzz DEPS leanguard_dds tinyxml2::tinyxml2)
leanguard_fuzz_target(wire_vehicle_state_fuzz
  DEPS leanguard_road_map leanguard_risk_estimator leanguard_dds)
leanguard_fuzz_target(wire_road_position_fuzz DEPS leanguard_risk_estimator leanguard_dds)
leanguard_fuzz_target(wire_road_horizon_fuzz DEPS leanguard_risk_estimator leanguard_dds)
leanguard_fuzz_target(wire_risk_assessment_fuzz DEPS leanguard_warning_arbiter leanguard_dds)
leanguard_fuzz_target(wire_rider_warning_fuzz DEPS leanguard_plant leanguard_dds)
leanguard_fuzz_target(wire_rider_command_fuzz DEPS leanguard_plant leanguard_dds)

get_property(built GLOBAL PROPERTY LEANGUARD_FUZZ_TARGETS)
set(fuzz_targets "")
foreach(name ${manifest_names})
  if(NOT name IN_LIST built)
    message(FATAL_ERROR "tests/fuzz/targets.txt names ${name}, which has no target here")
  endif()
  list(APPEND fuzz_targets ${name}_fuzz)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${fuzz_targets})

# Regenerates the wire targets' seeds after an IDL change (not part of fuzz_targets).
leanguard_executable(wire_seed_writer SOURCES wire_seed_writer.cpp DEPS leanguard_idl)
set_target_properties(wire_seed_writer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${fuzz_dir})
