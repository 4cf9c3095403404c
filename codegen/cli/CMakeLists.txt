add_executable(hamr main.cpp compile_command.cpp mission_command.cpp campaign_command.cpp)
target_link_libraries(hamr PRIVATE hamr::codegen hamr::mission hamr::campaign CLI11::CLI11)
