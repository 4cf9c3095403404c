hamr_add_gtest(control_test
  SOURCES dare_test.cpp discretize_test.cpp lqr_test.cpp cascade_controller_test.cpp no_alloc_test.cpp
          butterworth_lowpass_test.cpp incremental_inversion_test.cpp
  LIBS hamr::control hamr_test_support)
# (S-2) of indi_stability.hpp over the compiler's predictions for every airframe in airframes/.
hamr_add_gtest(indi_stability_test
  SOURCES indi_stability_test.cpp
  LIBS hamr::control hamr::campaign hamr::compiler)
