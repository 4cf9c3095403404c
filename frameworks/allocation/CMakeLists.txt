add_library(hamr_allocation
  src/generalized_inverse.cpp
  src/bounded_least_squares.cpp
  src/prioritized_desaturation.cpp
  src/algorithm1.cpp
  src/policies.cpp
  src/control_allocator.cpp
  src/bounded_quadratic_allocation.cpp
  src/optimal_allocation.cpp)
add_library(hamr::allocation ALIAS hamr_allocation)
target_include_directories(hamr_allocation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_allocation PUBLIC hamr::core Eigen3::Eigen)
target_compile_features(hamr_allocation PUBLIC cxx_std_20)
