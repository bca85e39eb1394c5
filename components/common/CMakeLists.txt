# leanguard_config: schema-checked YAML reading and located errors (no DDS).
leanguard_library(leanguard_config
  SOURCES config/config_error.cpp config/yaml_reader.cpp
  PUBLIC_DEPS yaml-cpp)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()
