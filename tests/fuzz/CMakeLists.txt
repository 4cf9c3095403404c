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
