# The `hamr` command-line application: the composition root, the one target
# that sees both the framework libraries and the codegen backend.
add_executable(hamr main.cpp compile_command.cpp mission_command.cpp campaign_command.cpp calibrate_command.cpp
                    export_command.cpp import_command.cpp assess_command.cpp pareto_command.cpp)
target_link_libraries(hamr PRIVATE hamr::codegen hamr::autopilot hamr::mission hamr::campaign hamr::assess CLI11::CLI11)
# ver_sw of the ULogs `hamr mission --ulog` writes.
target_compile_definitions(hamr PRIVATE HAMR_VERSION="${PROJECT_VERSION}")
