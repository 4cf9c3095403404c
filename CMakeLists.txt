cmake_minimum_required(VERSION 3.25)
project(hamr VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "health-aware multirotor control: airframe compiler and flight stack")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(HAMR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HAMR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HAMR_BUILD_EXAMPLES "Build the examples (generated airframe code)" ON)
option(HAMR_FUZZ "Build the libFuzzer targets (tests/fuzz); instruments the whole build with ASan+UBSan (clang only)" OFF)

if(HAMR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HAMR_FUZZ=ON needs clang (libFuzzer); CMAKE_CXX_COMPILER_ID is "
                        "'${CMAKE_CXX_COMPILER_ID}'. Configure a fresh build directory with "
                        "CC=clang CXX=clang++ (see tests/fuzz/run.sh).")
  endif()
  # Coverage instrumentation + sanitizers for every translation unit; the fuzz
  # executables add -fsanitize=fuzzer (libFuzzer's main) at link time. UBSan
  # findings abort so that libFuzzer records them as crashes.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Dependencies: Debian packages only, found by find_package -------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

# MPI (Open MPI from Debian: libopenmpi-dev openmpi-bin) lets `hamr campaign`
# run under mpirun; only frameworks/campaign/src/process_group.cpp uses it.
find_package(MPI COMPONENTS CXX)
option(HAMR_MPI "Build hamr campaign with MPI (mpirun -np N hamr campaign ...)" ${MPI_CXX_FOUND})
if(HAMR_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "HAMR_MPI=ON but no MPI was found (Debian: apt-get install libopenmpi-dev openmpi-bin), "
                      "or configure with -DHAMR_MPI=OFF")
elseif(HAMR_MPI)
  message(STATUS "hamr: MPI ${MPI_CXX_VERSION} found: hamr campaign runs under ${MPIEXEC_EXECUTABLE} (HAMR_MPI=ON)")
elseif(MPI_CXX_FOUND)
  message(STATUS "hamr: building without MPI (HAMR_MPI=OFF): hamr campaign runs in one process and refuses "
                 "to run under mpirun")
else()
  message(STATUS "hamr: MPI not found, building without it (HAMR_MPI=OFF): hamr campaign runs in one process "
                 "and refuses to run under mpirun; for MPI install libopenmpi-dev openmpi-bin")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

include(codegen/cmake/HamrAirframe.cmake)

add_subdirectory(frameworks)
add_subdirectory(codegen)

if(HAMR_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(HAMR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(HAMR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/benchmarks)
endif()

if(HAMR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
