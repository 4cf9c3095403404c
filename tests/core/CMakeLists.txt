# Tests of hamr::core: the one number syntax and the one input-file reader;
# the components for outputs: atomic output, the escaping of names for gnuplot
# and DOT (checked against the installed programs), the name -> file-name
# mapping, the process runner and the thread pool.
hamr_add_gtest(core_test
  SOURCES number_test.cpp input_file_test.cpp atomic_output_test.cpp escape_test.cpp file_names_test.cpp names_test.cpp process_test.cpp
    parallel_test.cpp html_page_test.cpp
  LIBS hamr::core hamr_test_files)
