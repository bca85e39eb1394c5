# Benchmarks: each prints a ratio against a baseline measured in the same run. Every folder with
# a CMakeLists.txt is one (bench/lib holds the scripts' shared helpers).
file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${bench_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
