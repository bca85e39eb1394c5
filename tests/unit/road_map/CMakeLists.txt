leanguard_gtest(road_map_tests
  SOURCES road_map_core_test.cpp road_map_config_test.cpp
  DEPS leanguard_road_map)
