# hamr_test_support: helpers shared by the module test programs.
# MallocCounter interposes glibc's malloc family, so link it only into test
# executables (never into a framework library).
add_library(hamr_test_support STATIC malloc_counter.cpp linalg.cpp)
# It defines malloc itself: never in a unity source with other code.
set_source_files_properties(malloc_counter.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(hamr_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(hamr_test_support PUBLIC cxx_std_20)
target_link_libraries(hamr_test_support PUBLIC Eigen3::Eigen)
if(HAMR_SANITIZE)
  # ASan interposes malloc itself: counting is off, the no-allocation tests skip
  # (they run in the uninstrumented build).
  target_compile_definitions(hamr_test_support PRIVATE HAMR_SANITIZE)
endif()

# hamr_test_files: header-only temp directories, file I/O and command runner.
add_library(hamr_test_files INTERFACE)
target_include_directories(hamr_test_files INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(hamr_test_files INTERFACE cxx_std_20)
