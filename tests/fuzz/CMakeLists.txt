# libFuzzer targets of the file loaders (added by the top-level CMakeLists.txt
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

# ctest (the sanitized build): each target runs every input of its seed
# corpus and of its kept regressions (tests/fuzz/regressions/<target>) once
# (-runs=0: execute the corpus, generate nothing), so a loader change that
# brings back a crash or a leak fails the suite, not only the timed fuzzing.
function(hamr_add_corpus_test name)
  set(dirs)
  foreach(d ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    if(IS_DIRECTORY ${d})
      list(APPEND dirs ${d})
    endif()
  endforeach()
  add_test(NAME ${name}.corpus COMMAND ${name} -runs=0 ${dirs})
  set_tests_properties(${name}.corpus PROPERTIES TIMEOUT 300)
endfunction()
hamr_add_corpus_test(fuzz_airframe ${PROJECT_SOURCE_DIR}/airframes ${PROJECT_SOURCE_DIR}/tests/airframe/data)
hamr_add_corpus_test(fuzz_mission ${PROJECT_SOURCE_DIR}/examples/octorotor_reference
                     ${PROJECT_SOURCE_DIR}/tests/mission/data ${PROJECT_SOURCE_DIR}/tests/campaign/data)
hamr_add_corpus_test(fuzz_campaign ${PROJECT_SOURCE_DIR}/examples/octorotor_reference
                     ${PROJECT_SOURCE_DIR}/tests/campaign/data)
