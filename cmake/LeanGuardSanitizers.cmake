# The checked builds (docs/testing.md): LEANGUARD_SANITIZE compiles and links every target,
# generated code included, with AddressSanitizer (leaks included) and UndefinedBehaviorSanitizer,
# and any undefined behaviour aborts the program instead of printing and going on, so that a
# test or a fuzz run fails on it. LEANGUARD_FUZZ adds libFuzzer's coverage instrumentation and
# the fuzz targets of tests/fuzz; it needs clang and implies LEANGUARD_SANITIZE.
option(LEANGUARD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LEANGUARD_FUZZ "Build the libFuzzer targets (clang; implies LEANGUARD_SANITIZE)" OFF)

if(LEANGUARD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LEANGUARD_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(LEANGUARD_SANITIZE ON)
endif()

if(LEANGUARD_SANITIZE)
  set(sanitizers -fsanitize=address,undefined)
  add_compile_options(${sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(${sanitizers})
  if(LEANGUARD_FUZZ)
    # Coverage feedback from every library the targets reach; each target links the fuzzer's
    # main itself (tests/fuzz/CMakeLists.txt).
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()
