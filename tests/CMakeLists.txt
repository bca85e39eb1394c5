# tests/unit/<component>: pure libraries in-process. tests/integration: real processes.
# Every folder with a CMakeLists.txt is added: a test folder cannot be dropped silently.
file(GLOB unit_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${unit_dirs})
  if(IS_DIRECTORY ${dir})
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(integration)
# tests/interop: LeanGuard's bus with a second DDS vendor (docs/interop.md).
add_subdirectory(interop/cyclone)

# What `ctest -L unit` runs, and nothing else: the sanitizer build (launch_scripts/sanitize.sh)
# builds only this. road_tool and road_map_node serve the road's bad-input test.
get_property(unit_test_targets GLOBAL PROPERTY LEANGUARD_UNIT_TEST_TARGETS)
add_custom_target(unit_tests DEPENDS ${unit_test_targets} road_tool road_map_node)

if(LEANGUARD_FUZZ)
  add_subdirectory(fuzz)
endif()
