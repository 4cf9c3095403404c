hamr_add_gtest(controllability_test
  SOURCES acai_test.cpp exact_predicates_test.cpp enumeration_test.cpp symmetry_test.cpp
  LIBS hamr::controllability hamr::exact hamr::airframe hamr_test_files)
hamr_optimised_test_sources(symmetry_test.cpp)
