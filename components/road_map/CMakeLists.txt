# leanguard_road_map: the map ECU's logic (validation, per-vehicle map matching, horizon
# triggering) and its node config, pure C++ on plain value types. The node main only converts
# between it and the wire types.
leanguard_library(leanguard_road_map
  SOURCES road_map_core.cpp road_map_config.cpp
  PUBLIC_DEPS leanguard_road leanguard_config)

leanguard_executable(road_map_node OUTPUT_NAME road_map SOURCES road_map_main.cpp
  DEPS leanguard_road_map leanguard_dds)
