if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/generated_airframe/CMakeLists.txt)
  add_subdirectory(generated_airframe)
endif()
