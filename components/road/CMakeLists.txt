# leanguard_road: exact road geometry, profiles, map matching and horizon; YAML and OpenDRIVE
# loaders. Pure C++, no DDS: used by the road_map node and by the simulated world.
leanguard_library(leanguard_road
  SOURCES
    segment.cpp spiral.cpp poly3.cpp param_poly3.cpp profile.cpp road.cpp
    horizon.cpp map_matcher.cpp road_yaml.cpp opendrive.cpp road_file.cpp route.cpp
  PUBLIC_DEPS leanguard_config leanguard_fields Eigen3::Eigen
  PRIVATE_DEPS tinyxml2::tinyxml2)

# Inspection CLI: segments, profile CSV, map-matching query.
leanguard_executable(road_tool SOURCES tools/road_tool.cpp DEPS leanguard_road CLI11::CLI11)
