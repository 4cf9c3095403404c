# Tests of the autopilot exports (hamr::autopilot): each format read back and
# the autopilot's effectiveness or mix recomputed with the formula of its own
# source; the single-failure comparison; the `hamr export` command; the PX4
# import (round trips, PX4's x500, the refusals) and the `hamr import` command.
hamr_add_gtest(autopilot_test
  SOURCES px4_parameters_test.cpp ardupilot_script_test.cpp betaflight_cli_test.cpp failure_handling_test.cpp
          export_cli_test.cpp px4_import_test.cpp import_cli_test.cpp stock_frames_test.cpp
  LIBS hamr::autopilot hamr_test_support hamr_test_files)
target_include_directories(autopilot_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/codegen)  # codegen_test_util.hpp
add_dependencies(autopilot_test hamr)  # export_cli_test and import_cli_test run ${HAMR_BINARY_DIR}/bin/hamr
target_compile_definitions(autopilot_test PRIVATE HAMR_AUTOPILOT_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
