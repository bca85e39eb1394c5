# warning_arbiter: thin DDS wrapper around leanguard_arbiter (components/arbiter).
leanguard_executable(warning_arbiter_node OUTPUT_NAME warning_arbiter
  SOURCES warning_arbiter_main.cpp DEPS leanguard_arbiter leanguard_dds)
# Where the node finds its shipped config when --config is not given (LEANGUARD_CONFIG_DIR
# overrides at run time).
target_compile_definitions(warning_arbiter_node PRIVATE
  LEANGUARD_SOURCE_CONFIG_DIR="${LEANGUARD_CONFIG_DIR}")
