# Tests of hamr assess: the thrusts of a log's flight (synthetic logs written
# by the writer, the public PX4 logs of tests/flightlog/data), the replay, a
# hamr run's own ULog (hamr mission --ulog) assessed again, and the commands.
hamr_add_gtest(assess_test LONG
  SOURCES flight_thrusts_test.cpp assessment_test.cpp mission_ulog_test.cpp assess_cli_test.cpp
  LIBS hamr::assess hamr::autopilot hamr::mission yaml-cpp hamr_test_files)
target_include_directories(assess_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/codegen ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(assess_test hamr)  # assess_cli_test runs ${HAMR_BINARY_DIR}/bin/hamr
