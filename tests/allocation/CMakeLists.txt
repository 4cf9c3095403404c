hamr_add_gtest(allocation_test
  SOURCES generalized_inverse_test.cpp bounded_least_squares_test.cpp prioritized_desaturation_test.cpp algorithm1_test.cpp policies_test.cpp
          control_allocator_test.cpp optimal_allocation_test.cpp
  LIBS hamr::allocation hamr_test_support)
hamr_optimised_test_sources(bounded_least_squares_test.cpp prioritized_desaturation_test.cpp optimal_allocation_test.cpp)
