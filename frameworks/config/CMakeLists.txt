# hamr::config -- reading hamr's YAML input files: the strict YAML reader
# (every key known and given once, numbers in hamr's one syntax, enums by
# their name tables) and the per-flight settings (sensors, plant, fault
# detection) that mission and campaign files share.
add_library(hamr_config src/yaml_reader.cpp src/flight_settings.cpp)
add_library(hamr::config ALIAS hamr_config)
hamr_fuzz_coverage(src/yaml_reader.cpp src/flight_settings.cpp)  # what the fuzz targets drive (tests/fuzz)
target_include_directories(hamr_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_config
  PUBLIC hamr::estimation hamr::sim hamr::core
         yaml-cpp)  # public: include/hamr/config/yaml_reader.hpp includes it
target_compile_features(hamr_config PUBLIC cxx_std_20)
