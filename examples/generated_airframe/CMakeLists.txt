# Every airframe in airframes/ becomes a generated-code library hamr::airframe::<name>.
file(GLOB airframe_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/airframes/*.urdf)
foreach(file ${airframe_files})
  get_filename_component(name ${file} NAME_WE)
  hamr_add_airframe(NAME ${name} URDF ${file})
endforeach()

# An example that links one airframe by name and uses only its generated header.
add_executable(generated_airframe_demo main.cpp)
target_link_libraries(generated_airframe_demo PRIVATE hamr::airframe::octo_ppnnppnn)
