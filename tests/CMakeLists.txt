# hamr_unoptimised_test_program(TARGET): in the release build a test
# program's own sources are compiled at -O0. They are test bodies and glue,
# half of the build's compile time, and compile in about three quarters of it
# at -O0, while the code they exercise (the framework libraries, hamr,
# hamr_test_support, the Python module, the benchmarks) is built as it ships.
# Not in the sanitized build: the inline functions the libraries share with the
# test sources (Eigen's product kernels, ...) are linked once per program, and
# under ASan + UBSan the -O0 copies made the library code the tests run several
# times slower (EnumerationOverOrbits ran past ten minutes).
function(hamr_unoptimised_test_program target)
  if(NOT HAMR_SANITIZE)
    target_compile_options(${target} PRIVATE -O0)
  endif()
endfunction()
# hamr_optimised_test_sources(SOURCE...): the exceptions, test sources whose
# own loops are the work (brute forces, many seeds, exhaustive comparisons):
# they keep the build type's optimisation level (each then compiles on its
# own, outside the unity batches). Called in the directory of the sources.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _hamr_build_type)
string(REGEX MATCH "-O[0-9sz]" HAMR_TEST_HOT_OPTIMISATION "${CMAKE_CXX_FLAGS_${_hamr_build_type}}")
function(hamr_optimised_test_sources)
  if(HAMR_TEST_HOT_OPTIMISATION AND NOT HAMR_SANITIZE)
    set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_OPTIONS ${HAMR_TEST_HOT_OPTIMISATION})
  endif()
endfunction()

# hamr_add_gtest(NAME SOURCES src... LIBS lib... [ONE_PROCESS] [LONG])
# One GoogleTest executable per module; tests are registered with CTest by
# gtest_discover_tests (one process per test), or, with ONE_PROCESS, as one
# CTest test running the whole executable: for programs whose tests share
# process-wide fixtures that are expensive to build (the reference mission's
# sixteen flights, a campaign flown once), which one process per test would
# rebuild for every test. LONG gives the program's tests a CTest COST, so that
# `ctest -j` starts them first (on a fresh build CTest has no timings of its
# own, and a long test started last runs alone at the end). HAMR_SOURCE_DIR is
# available to the tests as a macro.
function(hamr_add_gtest name)
  cmake_parse_arguments(T "ONE_PROCESS;LONG" "" "SOURCES;LIBS" ${ARGN})
  set(cost 0)
  if(T_LONG)
    set(cost 100)
  endif()
  add_executable(${name} ${T_SOURCES})
  hamr_unoptimised_test_program(${name})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             HAMR_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(T_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 1200 COST ${cost})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST ${cost})
  endif()
endfunction()

# Shared test helpers (hamr_test_support), needed by the module tests below.
add_subdirectory(support)

# One folder per framework (core: its output components; exact is tested under controllability, whose
# verdicts use it), then the codegen backend, the autopilot exports and the cross-module properties.
foreach(dir core config airframe controllability reliability control allocation sim estimation mission campaign flightlog assess
            codegen autopilot properties)
  add_subdirectory(${dir})
endforeach()

# The Python module's pytest suite, and the installed package used by an outside project.
add_subdirectory(python)
add_subdirectory(install)

# The C++ sources follow .clang-format (tests/style/check_format.cmake); clang-format is one of
# examples/setup-debian.sh's packages. Its output differs between clang-format versions: the
# check runs only with the major version the style was applied with (Debian's, 14).
# The sources are the same for every build: the release suite checks them, the sanitized one not again.
find_program(HAMR_CLANG_FORMAT NAMES clang-format)
if(HAMR_SANITIZE)
  message(STATUS "code_format test: run by the release suite, not the sanitized one")
elseif(HAMR_CLANG_FORMAT)
  execute_process(COMMAND "${HAMR_CLANG_FORMAT}" --version OUTPUT_VARIABLE hamr_clang_format_version)
  if(hamr_clang_format_version MATCHES "version 14\\.")
    add_test(NAME code_format COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${HAMR_CLANG_FORMAT}
                                      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.cmake)
  else()
    message(STATUS "code_format test skipped: ${HAMR_CLANG_FORMAT} is not clang-format 14")
  endif()
else()
  message(STATUS "code_format test skipped: no clang-format (examples/setup-debian.sh installs it)")
endif()
