# hamr_add_airframe(NAME <name> URDF <file> [GRAVITY <g>])
#
# Compiles an airframe description at build time with `hamr compile --name
# <name>` and exposes the generated header as the INTERFACE library
# hamr::airframe::<name> (target hamr_airframe_<name>). Consumers include it as
#   #include <hamr/airframes/<name>.hpp>
# and use namespace hamr::airframes::<name>, whatever the URDF's robot name:
# <name> decides both. It must pass hamr's name rules unchanged (the file-name
# part [A-Za-z0-9_-] of hamr/core/file_names.hpp and the C++ identifier of
# the generated header: letters, digits and single '_', not a keyword); the
# tool refuses any other with one line "hamr: error: <input>: --name ...".
#
# The tool is the imported hamr::hamr of an installed hamr (this file is
# installed with hamrConfig.cmake: find_package(hamr CONFIG REQUIRED)), or the
# hamr target inside hamr's own build.
function(hamr_add_airframe)
  cmake_parse_arguments(AF "" "NAME;URDF;GRAVITY" "" ${ARGN})
  if(NOT AF_NAME OR NOT AF_URDF)
    message(FATAL_ERROR "hamr_add_airframe: NAME and URDF are required")
  endif()
  if(NOT IS_ABSOLUTE "${AF_URDF}")
    set(AF_URDF "${CMAKE_CURRENT_SOURCE_DIR}/${AF_URDF}")
  endif()
  if(NOT EXISTS "${AF_URDF}")
    message(FATAL_ERROR "hamr_add_airframe(${AF_NAME}): ${AF_URDF} does not exist")
  endif()
  if(NOT AF_GRAVITY)
    set(AF_GRAVITY 9.81)
  endif()
  if(TARGET hamr::hamr)
    set(tool hamr::hamr)
    set(tool_dependency $<TARGET_FILE:hamr::hamr>)
  elseif(TARGET hamr)
    set(tool hamr)
    set(tool_dependency hamr)
  else()
    message(FATAL_ERROR "hamr_add_airframe(${AF_NAME}): no hamr tool; call find_package(hamr CONFIG REQUIRED) first")
  endif()
  set(out_dir "${PROJECT_BINARY_DIR}/generated/${AF_NAME}")
  set(header "${out_dir}/hamr/airframes/${AF_NAME}.hpp")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND ${tool} compile "${AF_URDF}" -o "${out_dir}/hamr/airframes" --name "${AF_NAME}" --gravity ${AF_GRAVITY} --quiet --no-svg
    DEPENDS ${tool_dependency} "${AF_URDF}"
    COMMENT "hamr compile ${AF_NAME}"
    VERBATIM)
  add_library(hamr_airframe_${AF_NAME} INTERFACE "${header}")
  add_library(hamr::airframe::${AF_NAME} ALIAS hamr_airframe_${AF_NAME})
  target_include_directories(hamr_airframe_${AF_NAME} INTERFACE "${out_dir}")
  target_compile_features(hamr_airframe_${AF_NAME} INTERFACE cxx_std_20)
endfunction()
