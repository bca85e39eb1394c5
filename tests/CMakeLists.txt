# tests/unit/<component>: pure libraries in-process. tests/integration: real processes.
# Every folder with a CMakeLists.txt is added: a test folder cannot be dropped silently.
file(GLOB unit_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${unit_dirs})
  if(IS_DIRECTORY ${dir})
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(integration)
