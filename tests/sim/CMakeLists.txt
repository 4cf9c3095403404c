hamr_add_gtest(sim_test
  SOURCES model_test.cpp integrator_test.cpp motor_dynamics_test.cpp sensors_test.cpp esc_telemetry_test.cpp trajectory_test.cpp
  LIBS hamr::sim hamr_test_support)
