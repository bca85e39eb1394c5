# The risk library's tests; several check it against the simulated world's DIP model
# (leanguard_model), an independent derivation of the same physics.
foreach(t oracle brute_force plant_consistency preview bad_input fast_path equilibrium preview_scan
    advice safe_speed_memory)
  leanguard_gtest(risk_${t}_tests SOURCES ${t}_test.cpp DEPS leanguard_risk leanguard_model
    LABELS risk)
endforeach()
