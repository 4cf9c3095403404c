# Tests of hamr::core: the one number syntax and the one input-file reader.
hamr_add_gtest(core_test
  SOURCES number_test.cpp input_file_test.cpp
  LIBS hamr::core hamr_test_files)
