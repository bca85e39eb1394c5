leanguard_gtest(config_tests SOURCES yaml_reader_test.cpp config_file_test.cpp config_dir_test.cpp
  DEPS leanguard_config)
