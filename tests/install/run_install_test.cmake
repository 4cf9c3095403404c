# cmake -DHAMR_BINARY_DIR=... -DHAMR_SOURCE_DIR=... -DCONSUMER_SOURCE_DIR=... -DWORK_DIR=...
#       -DCXX_COMPILER=... -DBUILD_TYPE=... -P run_install_test.cmake
#
# 1. cmake --install HAMR_BINARY_DIR --prefix WORK_DIR/prefix (a fresh one);
# 2. configure the consumer with that prefix as the only place to find hamr;
# 3. build it (hamr_add_airframe runs the installed hamr tool);
# 4. run it (it checks what it links, see consumer/main.cpp);
# 5. with PYTHON (the Python module is built): import the installed module
#    from P/lib/python3/dist-packages and compile an airframe.
# Any failing step fails the test with its output.
function(step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "install test: ${name} failed (${status}):\n${out}\n${err}")
  endif()
  message(STATUS "install test: ${name}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
step("install" ${CMAKE_COMMAND} --install "${HAMR_BINARY_DIR}" --prefix "${prefix}")
foreach(f bin/hamr lib/cmake/hamr/hamrConfig.cmake lib/cmake/hamr/HamrAirframe.cmake
          include/hamr/compiler/compiled_airframe.hpp include/hamr/exact/exact_predicates.hpp)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "install test: ${prefix}/${f} was not installed")
  endif()
endforeach()
step("configure the consumer" ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build"
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
     -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DHAMR_SOURCE_DIR=${HAMR_SOURCE_DIR})
step("build the consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
step("run the consumer" "${WORK_DIR}/build/consumer")
message(STATUS "${step_output}")
if(PYTHON)
  step("import the installed Python module" ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/lib/python3/dist-packages
       ${PYTHON} -c "import hamr; a = hamr.compile('${HAMR_SOURCE_DIR}/airframes/quad_x.urdf'); print(hamr.__file__, a)")
  message(STATUS "${step_output}")
endif()
