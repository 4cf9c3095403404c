add_library(hamr_airframe src/airframe.cpp src/urdf_loader.cpp)
add_library(hamr::airframe ALIAS hamr_airframe)
hamr_fuzz_coverage(src/airframe.cpp src/urdf_loader.cpp)  # the loaders the fuzz targets drive (tests/fuzz)
target_include_directories(hamr_airframe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# console_bridge is urdfdom's logger (a dependency of liburdfdom-dev); the
# loader silences it and reports urdfdom's errors in its own one-line format.
if(NOT TARGET console_bridge::console_bridge)
  find_package(console_bridge REQUIRED)
endif()
target_link_libraries(hamr_airframe PUBLIC hamr::core Eigen3::Eigen
                      PRIVATE hamr::exact urdfdom::urdfdom_model tinyxml2::tinyxml2
                              console_bridge::console_bridge)
