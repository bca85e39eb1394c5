# One folder per concept: shared config and DDS code, pure component libraries, node mains.
add_subdirectory(common)
foreach(component wire road risk arbiter plant road_map risk_estimator warning_arbiter recorder tools score)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
