hamr_add_gtest(properties_test
  SOURCES allocation_property_test.cpp enumeration_property_test.cpp dare_property_test.cpp
  LIBS hamr::controllability hamr::allocation hamr::control hamr::reliability hamr::airframe hamr_test_support)
# The verdict rule (docs/verdict_rule.md) on symmetric airframes written as URDF text in several
# ways and loaded through the real loader (symmetric_airframe.hpp).
hamr_add_gtest(verdict_property_test
  SOURCES verdict_symmetry_property_test.cpp verdict_literature_test.cpp
  LIBS hamr::controllability hamr::airframe)
