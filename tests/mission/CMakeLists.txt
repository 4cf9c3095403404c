# Tests of hamr::mission (mission files, fly(), reports) and of the
# `hamr mission` command.
hamr_add_gtest(mission_test LONG
  SOURCES mission_config_test.cpp lawnmower_test.cpp cli_test.cpp output_safety_test.cpp report_page_test.cpp
          pareto_test.cpp
  LIBS hamr::mission hamr::compiler yaml-cpp hamr_test_files)
hamr_optimised_test_sources(lawnmower_test.cpp)
# The flight and report tests share the reference mission's nineteen flights
# (reference_runs(), flown once per process): one process for all of them.
# Not in the sanitized build: its suite leaves these full-length flights out
# (the asan test preset, docs/testing.md), so they are not built there either.
set(programs mission_test)
if(NOT HAMR_SANITIZE)
  hamr_add_gtest(mission_flight_test ONE_PROCESS LONG
    SOURCES flight_test.cpp closed_loop_test.cpp reports_test.cpp calibration_test.cpp
    LIBS hamr::mission hamr::compiler yaml-cpp hamr_test_files)
  list(APPEND programs mission_flight_test)
endif()
foreach(t IN LISTS programs)
  target_compile_definitions(${t} PRIVATE
    HAMR_MISSION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HAMR_CLI="$<TARGET_FILE:hamr>")
  add_dependencies(${t} hamr)
endforeach()
