# The simulated world: DIP model, tyres, rider, integrator, scenario stepping.
foreach(part model rider integrator scenario)
  add_subdirectory(${part})
endforeach()
