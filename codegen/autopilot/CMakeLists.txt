# hamr::autopilot -- the airframe exported to autopilots (hamr export): PX4
# control-allocation parameters, an ArduPilot scripted motor matrix and a
# Betaflight custom mixer, each a pure function from a compiled airframe to
# text, with the autopilot's own single-failure handling beside hamr's
# verdicts in the header (docs/export.md); and the inverse for PX4 (hamr
# import): a QGroundControl parameter file read into a parameter set, and the
# airframe URDF of a parameter set; and the airframe in PX4 flight logs (the
# parameters hamr mission --ulog writes, the airframe hamr assess reads).
add_library(hamr_autopilot
  src/autopilot_frames.cpp
  src/stock_frames.cpp
  src/motor_mix.cpp
  src/failure_handling.cpp
  src/export_text.cpp
  src/px4_parameters.cpp
  src/ardupilot_script.cpp
  src/betaflight_cli.cpp
  src/export.cpp
  src/qgc_parameter_file.cpp
  src/px4_import.cpp
  src/px4_log.cpp)
add_library(hamr::autopilot ALIAS hamr_autopilot)
target_include_directories(hamr_autopilot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_autopilot PUBLIC hamr::compiler hamr::assess hamr::flightlog PRIVATE hamr::core)
