# The Python module `hamr` (pybind11, Debian's pybind11-dev): thin bindings of
# the libraries the hamr tool uses (src/bindings.hpp), built into
# build/python/hamr.<abi>.so, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import hamr"
# works, and installed to <prefix>/lib/python3/dist-packages (where Debian's
# python3 finds it for the prefix /usr). docs/python.md.
# NO_EXTRAS: no link-time optimisation of the bindings (it only lengthens the
# link; the numerical code is in the static libraries) and no stripping.
pybind11_add_module(hamr_python MODULE NO_EXTRAS
  src/hamr_module.cpp src/bind_airframe.cpp src/bind_mission.cpp src/bind_campaign.cpp src/bind_flightlog.cpp
  src/bind_assess.cpp src/mission_argument.cpp)
set_target_properties(hamr_python PROPERTIES OUTPUT_NAME hamr LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(hamr_python PRIVATE hamr::campaign hamr::mission hamr::codegen hamr::autopilot hamr::flightlog
                                          hamr::assess)
target_compile_definitions(hamr_python PRIVATE HAMR_VERSION="${PROJECT_VERSION}")
install(TARGETS hamr_python LIBRARY DESTINATION lib/python3/dist-packages)
# Its pytest suite: tests/python/CMakeLists.txt.
