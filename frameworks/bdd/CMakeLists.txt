# hamr::bdd: decision diagrams of monotone functions of the rotors. BuDDy
# (Debian libbdd-dev, cmake/FindBuDDy.cmake) is behind the one translation
# unit src/diagram_builder.cpp; the node array and its walks need no BuDDy.
add_library(hamr_bdd src/decision_diagram.cpp src/diagram_builder.cpp)
add_library(hamr::bdd ALIAS hamr_bdd)
target_include_directories(hamr_bdd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(hamr_bdd PUBLIC cxx_std_20)
target_link_libraries(hamr_bdd PUBLIC hamr::core PRIVATE BuDDy::BuDDy)
# BuDDy's header is C with a C++ layer and global state; keep it out of the unity blob.
set_source_files_properties(src/diagram_builder.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
