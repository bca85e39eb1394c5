# leanguard_config: schema-checked YAML reading and located errors (no DDS).
leanguard_library(leanguard_config
  SOURCES config/config_error.cpp config/config_file.cpp config/yaml_reader.cpp
          config/node_config.cpp
  PUBLIC_DEPS yaml-cpp)

# leanguard_health: what a process counts about itself (no DDS).
leanguard_library(leanguard_health
  SOURCES health/health_counters.cpp health/percentile_window.cpp
  PUBLIC_DEPS Threads::Threads)

add_subdirectory(dds)
