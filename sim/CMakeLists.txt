# The simulated world: DIP model, tyres, rider, integrator, scenario runner.
foreach(part model rider integrator scenario)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
