add_library(hamr_compiler src/compiled_airframe.cpp)
add_library(hamr::compiler ALIAS hamr_compiler)
target_include_directories(hamr_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_compiler PUBLIC hamr::airframe hamr::controllability hamr::reliability)
