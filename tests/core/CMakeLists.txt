# Tests of hamr::core's output components: atomic output.
hamr_add_gtest(core_test
  SOURCES atomic_output_test.cpp
  LIBS hamr::core hamr_test_files)
