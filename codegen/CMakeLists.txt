# The compiler's generated-code backend: from a compiled airframe
# (hamr::compiler) to the JSON report, the generated C++ header and the RBD
# drawing (backend/), and the CMake function hamr_add_airframe (cmake/) that
# runs `hamr compile` at build time. Codegen sits above the frameworks and
# below the application (frameworks/cli): it links framework libraries, no
# framework library links it (checked, see the top-level CMakeLists.txt).
add_subdirectory(backend)
set_property(GLOBAL APPEND PROPERTY HAMR_CODEGEN_TARGETS hamr_codegen)
