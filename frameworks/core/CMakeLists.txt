add_library(hamr_core src/rotor_set.cpp src/number.cpp src/input_file.cpp)
add_library(hamr::core ALIAS hamr_core)
target_include_directories(hamr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(hamr_core PUBLIC cxx_std_20)
