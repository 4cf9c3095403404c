add_library(hamr_mission src/mission_config.cpp src/mission_model.cpp src/lawnmower.cpp src/closed_loop.cpp
                         src/loop_components.cpp src/run.cpp src/flights.cpp src/run_files.cpp src/run_csv.cpp src/table2.cpp
                         src/mission_figures.cpp src/mission_page.cpp src/reports.cpp src/observation.cpp
                         src/calibration.cpp src/calibration_fit.cpp src/calibration_report.cpp src/run_ulog.cpp
                         src/pareto.cpp)
add_library(hamr::mission ALIAS hamr_mission)
hamr_fuzz_coverage(src/mission_config.cpp src/run_files.cpp src/table2.cpp src/mission_figures.cpp src/mission_page.cpp
                   src/reports.cpp src/observation.cpp)  # what the fuzz targets drive (tests/fuzz)
target_include_directories(hamr_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hamr_mission
  PUBLIC hamr::config hamr::compiler hamr::sim hamr::estimation hamr::control hamr::allocation hamr::reliability
         hamr::flightlog hamr::core
         nlohmann_json::nlohmann_json)
