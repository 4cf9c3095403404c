# The `hamr` command-line application: the composition root, the one target
# that sees both the framework libraries and the codegen backend.
add_executable(hamr main.cpp compile_command.cpp mission_command.cpp campaign_command.cpp calibrate_command.cpp
                    export_command.cpp import_command.cpp)
target_link_libraries(hamr PRIVATE hamr::codegen hamr::autopilot hamr::mission hamr::campaign CLI11::CLI11)
