find_package(Threads REQUIRED)
add_library(hamr_campaign src/campaign_config.cpp src/run_plan.cpp src/prediction.cpp src/fault_sets.cpp src/initial_reliability.cpp src/results.cpp src/results_csv.cpp src/campaign_summary.cpp src/disagreement.cpp src/executor.cpp
                          src/campaign.cpp src/campaign_runner.cpp src/partial_store.cpp src/campaign_driver.cpp
                          src/group_scheduler.cpp src/directory_lock.cpp src/process_group.cpp src/work_sharing.cpp
                          src/campaign_page.cpp)
add_library(hamr::campaign ALIAS hamr_campaign)
hamr_fuzz_coverage(src/campaign_config.cpp)  # the loaders the fuzz targets drive (tests/fuzz)
target_include_directories(hamr_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_campaign
  PUBLIC hamr::core hamr::mission hamr::compiler hamr::controllability nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads)
# MPI: only src/process_group.cpp includes <mpi.h> (see process_group.hpp).
if(HAMR_MPI)
  set_source_files_properties(src/process_group.cpp PROPERTIES COMPILE_DEFINITIONS HAMR_WITH_MPI=1)
  target_link_libraries(hamr_campaign PRIVATE MPI::MPI_CXX)
endif()
