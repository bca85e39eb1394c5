# Cyclone DDS on LeanGuard's bus (docs/interop.md): cyclone_sub and cyclone_pub, C programs on
# types that idlc generates from idl/, and the cyclone_interop test that runs them against the
# Fast DDS pipeline. install_deps.sh installs Cyclone DDS (cyclonedds-dev, cyclonedds-tools for
# idlc), so CI always builds this; elsewhere without it the test is registered all the same and
# is skipped (exit 77), or fails under CI=true, rather than silently missing.
find_package(CycloneDDS QUIET)
set(cyclone_test ${CMAKE_CURRENT_SOURCE_DIR}/cyclone_interop.sh)
if(NOT CycloneDDS_FOUND)
  message(STATUS "Cyclone DDS not found: cyclone_sub, cyclone_pub not built, cyclone_interop "
                 "will skip (launch_scripts/install_deps.sh installs it)")
  leanguard_script_test(cyclone_interop ${cyclone_test} TIMEOUT 240 LABELS interop)
  return()
endif()

# The types, as Fast DDS 2.9 sees them (idl/CMakeLists.txt): final extensibility, plain CDR,
# no type information on the wire.
file(GLOB idl_files ${PROJECT_SOURCE_DIR}/idl/*.idl)
idlc_generate(TARGET leanguard_cyclone_idl_gen FILES ${idl_files}
              INCLUDES ${PROJECT_SOURCE_DIR}/idl DEFAULT_EXTENSIBILITY final NO_TYPE_INFO)
set(generated "")
foreach(file ${idl_files})
  get_filename_component(name ${file} NAME_WE)
  list(APPEND generated ${CMAKE_CURRENT_BINARY_DIR}/${name}.c)
endforeach()
# Generated code is not ours to fix: compiled without the project's warnings, its headers
# included as system headers.
add_library(leanguard_cyclone_idl STATIC ${generated})
add_dependencies(leanguard_cyclone_idl leanguard_cyclone_idl_gen_generate)
target_include_directories(leanguard_cyclone_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(leanguard_cyclone_idl PUBLIC CycloneDDS::ddsc)

foreach(program cyclone_sub cyclone_pub)
  add_executable(${program} ${program}.c lgcy.c)
  target_link_libraries(${program} PRIVATE leanguard_cyclone_idl)
  # The contract header (topic prefixes, type names with their hashes) of the same IDL, as
  # LeanGuard's own build generates it (cmake/LeanGuardContract.cmake).
  add_dependencies(${program} leanguard_idl)
  target_include_directories(${program} SYSTEM PRIVATE ${CMAKE_BINARY_DIR}/gen)
  set_target_properties(${program} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                                              C_EXTENSIONS OFF)
  leanguard_warnings(${program})
endforeach()

leanguard_script_test(cyclone_interop ${cyclone_test} TIMEOUT 240 LABELS interop)
