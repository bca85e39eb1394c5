leanguard_gtest(rider_tests
  SOURCES stability_test.cpp roll_step_test.cpp integrator_hold_test.cpp warning_reaction_test.cpp
    curvature_entry_test.cpp leaned_turn_stability_test.cpp steady_bend_test.cpp
  DEPS leanguard_rider leanguard_integrator
  LABELS rider)
