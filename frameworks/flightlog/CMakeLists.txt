# hamr::flightlog -- PX4 ULog flight logs: the format (ulog_format), the
# resolved layouts of its formats (ulog_layout), a reader into a FlightLog
# (ulog_reader), a writer (ulog_writer) and PX4's topic layouts (px4_topics).
# Hand-written: Debian packages no ULog library (docs/flightlog.md).
add_library(hamr_flightlog
  src/ulog_format.cpp
  src/ulog_layout.cpp
  src/ulog_reader.cpp
  src/ulog_writer.cpp
  src/px4_topics.cpp)
add_library(hamr::flightlog ALIAS hamr_flightlog)
hamr_fuzz_coverage(src/ulog_format.cpp src/ulog_layout.cpp src/ulog_reader.cpp)  # driven by tests/fuzz/fuzz_ulog
target_include_directories(hamr_flightlog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_flightlog PUBLIC hamr::core)
target_compile_features(hamr_flightlog PUBLIC cxx_std_20)
