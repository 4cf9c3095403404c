find_package(Threads REQUIRED)
add_library(hamr_core src/rotor_set.cpp src/number.cpp src/input_file.cpp src/atomic_output.cpp src/escape.cpp src/process.cpp
  src/file_names.cpp src/gnuplot_figures.cpp src/names.cpp src/text.cpp src/html_page.cpp)
add_library(hamr::core ALIAS hamr_core)
hamr_fuzz_coverage(src/escape.cpp src/file_names.cpp src/names.cpp
  src/html_page.cpp)  # driven by tests/fuzz/fuzz_reports
target_include_directories(hamr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(hamr_core PUBLIC cxx_std_20)
target_link_libraries(hamr_core PUBLIC Threads::Threads)
