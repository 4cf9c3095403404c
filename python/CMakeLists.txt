# The Python module `hamr` (pybind11, Debian's pybind11-dev): thin bindings of
# the libraries the hamr tool uses (src/bindings.hpp), built into
# build/python/hamr.<abi>.so, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import hamr"
# works, and installed to <prefix>/lib/python3/dist-packages (where Debian's
# python3 finds it for the prefix /usr). docs/python.md.
pybind11_add_module(hamr_python MODULE
  src/hamr_module.cpp src/bind_airframe.cpp src/bind_mission.cpp src/bind_campaign.cpp)
set_target_properties(hamr_python PROPERTIES OUTPUT_NAME hamr LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(hamr_python PRIVATE hamr::campaign hamr::mission hamr::codegen hamr::autopilot)
install(TARGETS hamr_python LIBRARY DESTINATION lib/python3/dist-packages)

if(HAMR_BUILD_TESTS)
  # The pytest suite (tests/python) with Debian's python3, numpy, pytest and matplotlib.
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest, matplotlib"
                  RESULT_VARIABLE _hamr_python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(_hamr_python_test_modules EQUAL 0)
    add_test(NAME python_module
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
    set_tests_properties(python_module PROPERTIES
      TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HAMR_SOURCE_DIR=${PROJECT_SOURCE_DIR};HAMR_TOOL=$<TARGET_FILE:hamr>;MPLBACKEND=Agg")
  else()
    message(STATUS "hamr: python_module test skipped: ${Python3_EXECUTABLE} lacks numpy, pytest or matplotlib "
                   "(Debian: python3-numpy python3-pytest python3-matplotlib)")
  endif()
endif()
