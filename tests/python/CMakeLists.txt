# The pytest suite of the Python module (python/), run with Debian's python3,
# numpy, pytest and matplotlib (docs/python.md).
if(NOT TARGET hamr_python)
  message(STATUS "hamr: python_module test skipped: the Python module is not built")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest, matplotlib"
                RESULT_VARIABLE _hamr_python_test_modules OUTPUT_QUIET ERROR_QUIET)
if(NOT _hamr_python_test_modules EQUAL 0)
  message(STATUS "hamr: python_module test skipped: ${Python3_EXECUTABLE} lacks numpy, pytest or matplotlib "
                 "(Debian: python3-numpy python3-pytest python3-matplotlib)")
  return()
endif()
add_test(NAME python_module
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES
  TIMEOUT 600
  # No __pycache__ in the source tree.
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_BINARY_DIR}/python;HAMR_SOURCE_DIR=${PROJECT_SOURCE_DIR};HAMR_TOOL=$<TARGET_FILE:hamr>;MPLBACKEND=Agg")
