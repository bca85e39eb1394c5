leanguard_gtest(fields_tests SOURCES fields_test.cpp DEPS leanguard_wire)
