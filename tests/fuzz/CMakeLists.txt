# libFuzzer targets of the file loaders (the observation files of `hamr
# calibrate --observed` included), of the ULog reader and of the mission
# reports (names -> files and scripts) (added by the top-level CMakeLists.txt
# only with -DHAMR_FUZZ=ON, which instruments the whole build with
# ASan + UBSan, and libFuzzer coverage on the loader sources, see
# hamr_fuzz_coverage in the top-level CMakeLists.txt). Run with tests/fuzz/run.sh.
function(hamr_add_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

hamr_add_fuzzer(fuzz_airframe LIBS hamr::airframe)
hamr_add_fuzzer(fuzz_mission LIBS hamr::mission)
hamr_add_fuzzer(fuzz_campaign LIBS hamr::campaign hamr::mission)
hamr_add_fuzzer(fuzz_reports LIBS hamr::mission)
hamr_add_fuzzer(fuzz_ulog LIBS hamr::flightlog)
hamr_add_fuzzer(fuzz_observations LIBS hamr::mission)

# ctest (the sanitized build): each target runs every input of its seed
# corpus and of its kept regressions (tests/fuzz/regressions/<target>) once
# (run.sh --replay: the seeds of the timed fuzzing, -runs=0), so a loader
# change that brings back a crash or a leak fails the suite, not only the
# timed fuzzing.
foreach(name fuzz_airframe fuzz_mission fuzz_campaign fuzz_reports fuzz_ulog fuzz_observations)
  add_test(NAME ${name}.corpus COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh --replay ${PROJECT_BINARY_DIR} ${name})
  set_tests_properties(${name}.corpus PROPERTIES TIMEOUT 300)
endforeach()
