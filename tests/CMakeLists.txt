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
