add_library(hamr_codegen src/report.cpp src/generated_header.cpp)
add_library(hamr::codegen ALIAS hamr_codegen)
target_include_directories(hamr_codegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_codegen PUBLIC hamr::compiler nlohmann_json::nlohmann_json)
