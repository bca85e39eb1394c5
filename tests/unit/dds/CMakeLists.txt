leanguard_gtest(dds_tests
  SOURCES profile_policy_test.cpp participant_test.cpp qos_profiles_test.cpp
          loopback_locators_test.cpp endpoints_test.cpp health_publisher_test.cpp
          node_command_line_test.cpp drop_counter_test.cpp forged_sample_test.cpp
          security_test.cpp contract_test.cpp naming_test.cpp vehicle_filter_test.cpp
  DEPS leanguard_dds
  TIMEOUT 240)
target_compile_definitions(dds_tests PRIVATE
  LEANGUARD_PROFILES_XML="${PROJECT_SOURCE_DIR}/config/dds/leanguard_profiles.xml")
