hamr_add_gtest(estimation_test LONG
  SOURCES fixed_delay_detector_test.cpp residual_detector_test.cpp rpm_detector_test.cpp state_estimator_test.cpp
  LIBS hamr::estimation hamr_test_support)
hamr_optimised_test_sources(residual_detector_test.cpp)
