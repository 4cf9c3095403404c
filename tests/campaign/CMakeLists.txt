# Tests of hamr::campaign (campaign files, run plan, executor, results,
# resume) and of the `hamr campaign` command.
hamr_add_gtest(campaign_test LONG
  SOURCES campaign_config_test.cpp run_plan_test.cpp results_test.cpp disagreement_test.cpp work_sharing_test.cpp
          partial_store_test.cpp campaign_driver_test.cpp group_scheduler_test.cpp campaign_directory_test.cpp
          cli_test.cpp campaign_page_test.cpp
  LIBS hamr::campaign hamr::mission hamr::compiler hamr_test_files)
# The executor tests compare against one uninterrupted flight of a small
# campaign (uninterrupted(), flown once per process): one process for all.
# Not in the sanitized build: its suite leaves them out (the asan test preset,
# docs/testing.md), so they are not built there either.
set(programs campaign_test)
if(NOT HAMR_SANITIZE)
  hamr_add_gtest(campaign_executor_test ONE_PROCESS LONG
    SOURCES executor_test.cpp
    LIBS hamr::campaign hamr::mission hamr::compiler hamr_test_files)
  list(APPEND programs campaign_executor_test)
endif()
foreach(t IN LISTS programs)
  target_compile_definitions(${t} PRIVATE
    HAMR_CAMPAIGN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HAMR_CLI="$<TARGET_FILE:hamr>"
    HAMR_TEST_MPI=$<BOOL:${HAMR_MPI}>)
  add_dependencies(${t} hamr)
endforeach()

# `hamr campaign` under mpirun (2 and 3 ranks, --oversubscribe so that it also
# runs on a 1-core machine). Open MPI's mpirun refuses root (CI) unless told.
if(HAMR_MPI)
  add_executable(campaign_mpi_test mpi_cli_test.cpp)
  target_link_libraries(campaign_mpi_test PRIVATE hamr::campaign hamr_test_files GTest::gtest GTest::gtest_main)
  hamr_unoptimised_test_program(campaign_mpi_test)
  target_compile_definitions(campaign_mpi_test PRIVATE
    HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HAMR_CAMPAIGN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HAMR_CLI="$<TARGET_FILE:hamr>"
    HAMR_MPIEXEC="${MPIEXEC_EXECUTABLE}"
    $<$<BOOL:${HAMR_SANITIZE}>:HAMR_SANITIZE>)
  add_dependencies(campaign_mpi_test hamr)
  # COST 100: started first, like hamr_add_gtest(... LONG). One variable per
  # property: gtest_discover_tests (CMake 3.25) splits a
  # list value such as "A=1;B=1" into separate arguments.
  gtest_discover_tests(campaign_mpi_test DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 COST 100 ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1
               ENVIRONMENT_MODIFICATION OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=set:1)
endif()
