# Placeholder until the module lands: replace with the real library.
add_library(hamr_mission INTERFACE)
add_library(hamr::mission ALIAS hamr_mission)
target_include_directories(hamr_mission INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
