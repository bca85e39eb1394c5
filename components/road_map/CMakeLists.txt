# leanguard_road_map: the map ECU's logic (validation, per-vehicle map matching, horizon
# triggering) and its node config, pure C++ on plain value types. The node main only converts
# between it and the wire types, with road_map_wire (generated types only, no DDS runtime), which
# the batch runner uses too.
leanguard_library(leanguard_road_map
  SOURCES road_map_core.cpp road_map_config.cpp road_map_wire.cpp
  PUBLIC_DEPS leanguard_road leanguard_fields leanguard_tracking leanguard_wire leanguard_config leanguard_idl)

leanguard_executable(road_map_node OUTPUT_NAME road_map SOURCES road_map_main.cpp
  DEPS leanguard_road_map leanguard_dds)
