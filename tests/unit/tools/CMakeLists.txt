# replay's reading of a recorded ride (components/tools/recorded_ride.hpp).
leanguard_gtest(recorded_ride_tests SOURCES recorded_ride_test.cpp DEPS leanguard_recorded_ride)
