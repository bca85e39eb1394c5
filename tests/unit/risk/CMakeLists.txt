foreach(t oracle brute_force plant_consistency preview bad_input fast_path equilibrium preview_scan
    advice)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.cpp)
    leanguard_gtest(risk_${t}_tests SOURCES ${t}_test.cpp DEPS leanguard_risk LABELS risk)
    target_compile_definitions(risk_${t}_tests PRIVATE
      LEANGUARD_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
