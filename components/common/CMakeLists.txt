# leanguard_config: schema-checked YAML reading and located errors (no DDS).
leanguard_library(leanguard_config
  SOURCES config/config_error.cpp config/config_file.cpp config/yaml_reader.cpp
          config/node_config.cpp config/config_dir.cpp config/vehicle_slice.cpp
  PUBLIC_DEPS yaml-cpp)
# The shipped configs relative to the executable's folder (top CMakeLists.txt): the same for an
# installed binary and one in the build tree, so no absolute path is compiled in.
target_compile_definitions(leanguard_config PRIVATE
  LEANGUARD_CONFIG_DIR_FROM_BIN="${LEANGUARD_CONFIG_DIR_FROM_BIN}")

# leanguard_health: what a process counts about itself (no DDS).
leanguard_library(leanguard_health
  SOURCES health/health_counters.cpp health/percentile_window.cpp
  PUBLIC_DEPS Threads::Threads)

# leanguard_tracking: per-vehicle tracks, bounded, and the freshness of a source's samples by
# writer incarnation and seq (no DDS): the one rule road_map, risk_estimator and warning_arbiter
# share; and lockstep's gate, which states still await their warning.
leanguard_library(leanguard_tracking
  SOURCES tracking/vehicle_table_config.cpp tracking/lockstep_gate.cpp tracking/source_freshness.cpp
  PUBLIC_DEPS leanguard_config)

add_subdirectory(dds)
