# Tests of hamr::campaign (campaign files, run plan, executor, results,
# resume) and of the `hamr campaign` command.
hamr_add_gtest(campaign_test
  SOURCES campaign_config_test.cpp run_plan_test.cpp results_test.cpp disagreement_test.cpp executor_test.cpp
          cli_test.cpp
  LIBS hamr::campaign hamr::mission hamr::compiler hamr_test_files)
target_compile_definitions(campaign_test PRIVATE
  HAMR_CAMPAIGN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HAMR_CLI="$<TARGET_FILE:hamr>")
add_dependencies(campaign_test hamr)
