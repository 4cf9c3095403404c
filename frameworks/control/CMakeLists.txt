# Placeholder until the module lands: replace with the real library.
add_library(hamr_control INTERFACE)
add_library(hamr::control ALIAS hamr_control)
target_include_directories(hamr_control INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
