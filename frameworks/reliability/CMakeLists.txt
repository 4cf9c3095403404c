add_library(hamr_reliability src/structure_function.cpp src/rbd.cpp src/load_rate_signal.cpp src/component_reliability.cpp)
add_library(hamr::reliability ALIAS hamr_reliability)
target_include_directories(hamr_reliability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_reliability PUBLIC hamr::core hamr::bdd Eigen3::Eigen PRIVATE Boost::graph)
