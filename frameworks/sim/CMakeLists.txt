# Placeholder until the module lands: replace with the real library.
add_library(hamr_sim INTERFACE)
add_library(hamr::sim ALIAS hamr_sim)
target_include_directories(hamr_sim INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
