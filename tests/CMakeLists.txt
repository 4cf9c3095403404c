# hamr_add_gtest(NAME SOURCES src... LIBS lib...)
# One GoogleTest executable per module; tests are registered with CTest by
# gtest_discover_tests. HAMR_SOURCE_DIR is available to the tests as a macro.
function(hamr_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HAMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             HAMR_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Shared test helpers (hamr_test_support), needed by the module tests below.
add_subdirectory(support)

foreach(dir core airframe exact controllability reliability control allocation sim mission campaign codegen properties)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
