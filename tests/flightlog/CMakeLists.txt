# Tests of hamr::flightlog: the reader against pyulog's reading of two real
# PX4 logs (data/reference_pyulog.json), the layouts, writer round trips and
# every class of hostile file, and the seeds of tests/fuzz/fuzz_ulog.
hamr_add_gtest(flightlog_test
  SOURCES ulog_reference_test.cpp ulog_layout_test.cpp ulog_writer_test.cpp ulog_hostile_test.cpp fuzz_seeds_test.cpp
  LIBS hamr::flightlog hamr_test_files nlohmann_json::nlohmann_json)
