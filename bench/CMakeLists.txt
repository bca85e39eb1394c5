# Benchmarks: each prints a ratio against a baseline measured in the same run.
file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${bench_dirs})
  if(IS_DIRECTORY ${dir})
    add_subdirectory(${dir})
  endif()
endforeach()
