add_library(hamr_controllability src/acai.cpp src/enumeration.cpp src/symmetry.cpp src/verdict_band.cpp)
add_library(hamr::controllability ALIAS hamr_controllability)
target_include_directories(hamr_controllability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# hamr::allocation for its bounded least squares (the distance of G to a flat attainable set).
target_link_libraries(hamr_controllability PUBLIC hamr::airframe PRIVATE hamr::exact hamr::allocation hamr::bdd)
