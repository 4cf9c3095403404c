# The compiler's generated-code backend: from a compiled airframe
# (hamr::compiler) to the JSON report, the generated C++ header and the RBD
# drawing (backend/), to the autopilots' files (autopilot/), and the CMake
# function hamr_add_airframe (cmake/) that runs `hamr compile` at build time.
# Codegen sits above the frameworks and below the application (frameworks/cli):
# it links framework libraries, no framework library links it (checked, see
# the top-level CMakeLists.txt).
add_subdirectory(backend)    # hamr::codegen   JSON report, generated header, DOT
add_subdirectory(autopilot)  # hamr::autopilot PX4 / ArduPilot / Betaflight exports
set_property(GLOBAL APPEND PROPERTY HAMR_CODEGEN_TARGETS hamr_codegen hamr_autopilot)
