# Tests of hamr::mission (mission files, fly(), reports) and of the
# `hamr mission` command.
hamr_add_gtest(mission_test
  SOURCES mission_config_test.cpp flight_test.cpp reports_test.cpp cli_test.cpp
  LIBS hamr::mission hamr::compiler yaml-cpp hamr_test_files)
target_compile_definitions(mission_test PRIVATE
  HAMR_MISSION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HAMR_CLI="$<TARGET_FILE:hamr>")
add_dependencies(mission_test hamr)
