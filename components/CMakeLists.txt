# The product, one folder per concept: shared config and DDS code, pure component libraries and
# the node folders (core, config, wire conversions, thin main). Nothing here includes sim/ or
# harness/. Every folder is listed: a missing one is a configure error, not a silently smaller
# build.
add_subdirectory(common)
foreach(component vehicle wire road risk arbiter road_map risk_estimator warning_arbiter
                  recorder tools)
  add_subdirectory(${component})
endforeach()
