# The installed package, used the way an outside project would use it:
# `cmake --install` into a fresh prefix, then configure, build and run
# tests/install/consumer against that prefix only (run_install_test.cmake).
if(HAMR_SANITIZE)
  # The installed libraries would be instrumented; an outside consumer would
  # need the same -fsanitize flags to link them, which no consumer sets. The
  # packaging is the same in both builds and is tested in the release build.
  message(STATUS "install_consumer test skipped: HAMR_SANITIZE is ON (the release build runs it)")
  return()
endif()
set(python_check "")
if(TARGET hamr_python)  # also import the installed Python module
  set(python_check -DPYTHON=${Python3_EXECUTABLE})
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DHAMR_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DHAMR_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 ${python_check}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
# Configuring CGAL and compiling one translation unit against Eigen take a while.
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
