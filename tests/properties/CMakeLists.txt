hamr_add_gtest(properties_test
  SOURCES allocation_property_test.cpp enumeration_property_test.cpp dare_property_test.cpp
  LIBS hamr::controllability hamr::allocation hamr::control hamr::reliability hamr::airframe hamr_test_support)
