# Placeholder until the module lands: replace with the real library.
add_library(hamr_allocation INTERFACE)
add_library(hamr::allocation ALIAS hamr_allocation)
target_include_directories(hamr_allocation INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
