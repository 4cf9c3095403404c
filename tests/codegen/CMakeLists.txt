# Tests of the airframe compiler: pipeline, report, write_outputs, the `hamr compile` command
# (run as a process), and the generated headers linked by name.
hamr_add_gtest(codegen_test
  SOURCES report_test.cpp pipeline_test.cpp write_outputs_test.cpp cli_test.cpp output_safety_test.cpp
  LIBS hamr::codegen hamr_test_files)
# output_safety_test compiles generated headers with the project's compiler.
target_compile_definitions(codegen_test PRIVATE HAMR_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
# test_urdf.hpp: the quadrotor template the bad-input cases are derived from.
target_include_directories(codegen_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/airframe)
add_dependencies(codegen_test hamr)  # cli_test runs ${HAMR_BINARY_DIR}/bin/hamr

# Generated code: an uncontrollable airframe of our own (empty RBD arrays must compile), plus the
# airframes of examples/generated_airframe when those targets exist (HAMR_BUILD_EXAMPLES).
hamr_add_airframe(NAME same_spin_quad URDF data/same_spin_quad.urdf)
if(TARGET hamr::airframe::octo_ppnnppnn)
  set(generated_libs hamr::airframe::same_spin_quad hamr::airframe::octo_ppnnppnn)
  set(generated_defs "")
  foreach(name hexa_ppnnpn octoquad_x8 dodeca_y12 du2015_hexarotor quad_x coax_x8_repr hexa_pnpnpn_repr)
    if(TARGET hamr::airframe::${name})
      list(APPEND generated_libs hamr::airframe::${name})
      list(APPEND generated_defs HAMR_HAVE_${name})
    endif()
  endforeach()
  hamr_add_gtest(codegen_generated_test
    SOURCES generated_code_test.cpp
    LIBS hamr::codegen hamr_test_files ${generated_libs})
  target_compile_definitions(codegen_generated_test PRIVATE ${generated_defs})
  # A header evaluated by the structure function's decision diagram (no polynomial).
  hamr_add_airframe(NAME ring20_tw5 URDF ../data/large_airframes/ring20_tw5.urdf)
  hamr_add_gtest(codegen_generated_diagram_test
    SOURCES generated_diagram_test.cpp
    LIBS hamr::codegen hamr::airframe::ring20_tw5)
else()
  message(STATUS "codegen_generated_test skipped: hamr::airframe::octo_ppnnppnn does not exist "
                 "(HAMR_BUILD_EXAMPLES is OFF)")
endif()
