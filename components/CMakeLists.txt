# One folder per concept: shared config and DDS code, pure component libraries, node mains, and
# the in-process deployment (batch) above both the nodes and the simulated world, and the
# effectiveness score (score) above batch. Every folder is listed: a missing one is a configure
# error, not a silently smaller build.
add_subdirectory(common)
foreach(component fields vehicle wire road risk arbiter plant road_map risk_estimator warning_arbiter
                  recorder tools batch score)
  add_subdirectory(${component})
endforeach()
