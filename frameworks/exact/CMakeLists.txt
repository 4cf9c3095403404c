# The only translation unit of hamr that includes CGAL (slow to compile).
add_library(hamr_exact src/exact_predicates.cpp)
add_library(hamr::exact ALIAS hamr_exact)
target_include_directories(hamr_exact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(hamr_exact PUBLIC cxx_std_20)
target_link_libraries(hamr_exact PRIVATE CGAL::CGAL)
