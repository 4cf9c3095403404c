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
# The libraries are static and position independent, so that a shared object
# (the Python module, or an installed consumer's own shared library) can link
# them. Without semantic interposition GCC still inlines and optimises calls
# between functions of one translation unit as it does without -fPIC (nothing
# interposes symbols of a static library); clang does so by default.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()

option(HAMR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HAMR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HAMR_BUILD_EXAMPLES "Build the examples (generated airframe code)" ON)
option(HAMR_SANITIZE "Instrument every target with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(HAMR_FUZZ "Build the libFuzzer targets (tests/fuzz); implies HAMR_SANITIZE (clang only)" OFF)

if(HAMR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HAMR_FUZZ=ON needs clang (libFuzzer); CMAKE_CXX_COMPILER_ID is "
                        "'${CMAKE_CXX_COMPILER_ID}'. Configure a fresh build directory with "
                        "CC=clang CXX=clang++ (see tests/fuzz/run.sh).")
  endif()
  set(HAMR_SANITIZE ON)
endif()
# hamr_fuzz_coverage(SOURCES...): libFuzzer's coverage instrumentation for the
# sources that parse the fuzzed inputs (the loaders), called where their
# library is defined. Only those: the flight code the test suite runs in the
# same build stays free of the (slow) comparison tracing. The fuzz executables
# add -fsanitize=fuzzer (libFuzzer's main) at link time.
function(hamr_fuzz_coverage)
  if(HAMR_FUZZ)
    set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  endif()
endfunction()
if(HAMR_SANITIZE)
  # UBSan findings abort (a test or libFuzzer then fails instead of printing
  # and going on).
  # Line tables (not full debug info) are enough for file:line in the reports
  # and much cheaper to compile and link.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-gline-tables-only)
  else()
    add_compile_options(-g1)
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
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
# BuDDy (libbdd-dev) has no CMake config: codegen/cmake/FindBuDDy.cmake (installed with hamrConfig.cmake).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/codegen/cmake)
find_package(BuDDy REQUIRED)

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
include(codegen/cmake/HamrInstall.cmake)

add_subdirectory(frameworks)      # the libraries (hamr::core ... hamr::campaign)
add_subdirectory(codegen)         # the generated-code backend (hamr::codegen)
add_subdirectory(frameworks/cli)  # the `hamr` application, on top of both
hamr_install_package()            # cmake --install: libraries, headers, hamr, hamrConfig.cmake

# The Python module (python/): Debian's pybind11-dev and python3-dev to build;
# python3-numpy (and, for its tests, python3-pytest, python3-matplotlib) to use.
option(HAMR_PYTHON "Build the Python module hamr (python/, pybind11)" ON)
if(HAMR_PYTHON AND HAMR_SANITIZE)
  # An instrumented extension module loads only into a python3 started with the
  # sanitizer runtime preloaded (LD_PRELOAD), whose own allocations then fill
  # the leak report; the libraries it binds are the ones the sanitized C++
  # suite runs. The release build builds and tests the module.
  message(STATUS "hamr: Python module not built: HAMR_SANITIZE is ON (the release build tests it)")
elseif(HAMR_PYTHON)
  # Debian's python3 (with numpy), not the first python3 on PATH (which may be
  # another installation); -DPython3_EXECUTABLE=... chooses another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG)
  if(Python3_FOUND AND pybind11_FOUND)
    message(STATUS "hamr: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
    add_subdirectory(frameworks/python)
  else()
    message(STATUS "hamr: Python module not built: Python3 development files or pybind11 not found "
                   "(Debian: python3-dev pybind11-dev python3-pybind11)")
  endif()
endif()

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

# --- Layering check ------------------------------------------------------------
# Data flows one way: frameworks -> codegen -> the application. Fail the
# configure step when a framework library links a codegen target (directly or
# through any target it links) or has codegen/ in its include directories.
function(_hamr_collect_links target out)
  set(seen ${${out}})
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue t)
    if(NOT TARGET ${t})
      continue()
    endif()
    get_target_property(aliased ${t} ALIASED_TARGET)
    if(aliased)
      set(t ${aliased})
    endif()
    if(t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    set(links "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct ${t} LINK_LIBRARIES)
      if(direct)
        list(APPEND links ${direct})
      endif()
    endif()
    get_target_property(iface ${t} INTERFACE_LINK_LIBRARIES)
    if(iface)
      list(APPEND links ${iface})
    endif()
    foreach(l IN LISTS links)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
      list(APPEND queue ${l})
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()
get_property(_hamr_frameworks GLOBAL PROPERTY HAMR_FRAMEWORK_TARGETS)
get_property(_hamr_codegen GLOBAL PROPERTY HAMR_CODEGEN_TARGETS)
foreach(fw IN LISTS _hamr_frameworks)
  set(_reached "")
  _hamr_collect_links(${fw} _reached)
  foreach(cg IN LISTS _hamr_codegen)
    if(cg IN_LIST _reached)
      message(FATAL_ERROR "layering: framework library ${fw} links the codegen target ${cg}; "
                          "frameworks/ must not depend on codegen/ (data flows frameworks -> codegen -> application)")
    endif()
  endforeach()
  get_target_property(_incs ${fw} INCLUDE_DIRECTORIES)
  foreach(inc IN LISTS _incs)
    string(FIND "${inc}" "${PROJECT_SOURCE_DIR}/codegen" _at)
    if(_at EQUAL 0)
      message(FATAL_ERROR "layering: framework library ${fw} has codegen/ in its include path (${inc})")
    endif()
  endforeach()
endforeach()
