# Tests of hamr::campaign (campaign files, run plan, executor, results,
# resume) and of the `hamr campaign` command.
hamr_add_gtest(campaign_test
  SOURCES campaign_config_test.cpp run_plan_test.cpp results_test.cpp disagreement_test.cpp cli_test.cpp
  LIBS hamr::campaign hamr::mission hamr::compiler hamr_test_files)
# The executor tests compare against one uninterrupted flight of a small
# campaign (uninterrupted(), flown once per process): one process for all.
hamr_add_gtest(campaign_executor_test ONE_PROCESS
  SOURCES executor_test.cpp
  LIBS hamr::campaign hamr::mission hamr::compiler hamr_test_files)
foreach(t campaign_test campaign_executor_test)
  target_compile_definitions(${t} PRIVATE
    HAMR_CAMPAIGN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HAMR_CLI="$<TARGET_FILE:hamr>")
  add_dependencies(${t} hamr)
endforeach()
