# benchmarks: one executable per module, added by each module
add_executable(bench_reliability reliability_bench.cpp)
# hamr::compiler for the ring airframes' path sets (test_airframes.hpp).
target_link_libraries(bench_reliability PRIVATE hamr::reliability hamr::compiler benchmark::benchmark_main)
target_include_directories(bench_reliability PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_executable(bench_sim sim_bench.cpp)
target_link_libraries(bench_sim PRIVATE hamr::sim benchmark::benchmark_main)
add_executable(bench_allocation allocation_bench.cpp)
target_link_libraries(bench_allocation PRIVATE hamr::allocation benchmark::benchmark_main)
target_include_directories(bench_allocation PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # table1.hpp
add_executable(bench_airframe airframe_bench.cpp)
# urdfdom and tinyxml2 directly too: their own parse cost beside the loader's.
target_link_libraries(bench_airframe PRIVATE hamr::airframe urdfdom::urdfdom_model tinyxml2::tinyxml2
                                             benchmark::benchmark_main)
target_compile_definitions(bench_airframe PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_airframe PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # chain_urdf.hpp
add_executable(bench_controllability controllability_bench.cpp)
target_link_libraries(bench_controllability PRIVATE hamr::controllability benchmark::benchmark_main)
target_include_directories(bench_controllability PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # test_airframes.hpp
add_executable(bench_control control_bench.cpp)
target_link_libraries(bench_control PRIVATE hamr::control benchmark::benchmark_main)
target_include_directories(bench_control PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # table1.hpp
add_executable(bench_mission mission_bench.cpp)
target_link_libraries(bench_mission PRIVATE hamr::mission benchmark::benchmark_main)
target_compile_definitions(bench_mission PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_estimation estimation_bench.cpp)
target_link_libraries(bench_estimation PRIVATE hamr::estimation hamr::compiler benchmark::benchmark_main)
target_compile_definitions(bench_estimation PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_compiler compiler_bench.cpp)
target_link_libraries(bench_compiler PRIVATE hamr::codegen benchmark::benchmark_main)
target_compile_definitions(bench_compiler PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_compiler PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # test_airframes.hpp
add_executable(bench_campaign campaign_bench.cpp)
target_link_libraries(bench_campaign PRIVATE hamr::campaign benchmark::benchmark_main)
target_compile_definitions(bench_campaign PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_flightlog flightlog_bench.cpp)
target_link_libraries(bench_flightlog PRIVATE hamr::flightlog benchmark::benchmark_main)
target_compile_definitions(bench_flightlog PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_assess assess_bench.cpp)
target_link_libraries(bench_assess PRIVATE hamr::assess hamr::mission benchmark::benchmark_main)
target_compile_definitions(bench_assess PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
