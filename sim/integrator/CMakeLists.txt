# leanguard_integrator: CVODE integration of the DIP model with loss-of-control roots, plus a
# fixed-step RK4 baseline.
leanguard_library(leanguard_integrator
  SOURCES loss_of_control.cpp cvode_simulator.cpp rk4_simulator.cpp
  PUBLIC_DEPS leanguard_model SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense
              SUNDIALS::sunmatrixdense)
