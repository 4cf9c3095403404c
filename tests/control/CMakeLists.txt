hamr_add_gtest(control_test
  SOURCES dare_test.cpp discretize_test.cpp lqr_test.cpp cascade_controller_test.cpp no_alloc_test.cpp
  LIBS hamr::control hamr_test_support)
