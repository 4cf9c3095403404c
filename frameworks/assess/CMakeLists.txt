# hamr::assess -- the reliability assessment of a PX4 flight log (hamr assess,
# docs/assess.md): the thrusts of the log's flight (flight_thrusts), the
# reliability model (34)-(37) replayed on them (assessment) and the reports
# (assessment_report). The airframe comes from the caller: from a URDF, or
# from the log's parameters through the PX4 import of codegen/autopilot,
# which frameworks do not see.
include(GNUInstallDirs)
add_library(hamr_assess src/flight_thrusts.cpp src/assessment.cpp src/assessment_report.cpp src/log_assessment.cpp)
add_library(hamr::assess ALIAS hamr_assess)
target_include_directories(hamr_assess PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_assess PUBLIC hamr::flightlog hamr::compiler hamr::reliability hamr::core
                                         nlohmann_json::nlohmann_json)
target_compile_features(hamr_assess PUBLIC cxx_std_20)
# The default `reliability` section: the reference mission of this source
# tree, else the installed copy (installed with the airframe it names, so that
# its relative path holds).
set(_hamr_reference_mission_dir ${CMAKE_INSTALL_DATADIR}/hamr/examples/octorotor_reference)
target_compile_definitions(hamr_assess PRIVATE
  HAMR_REFERENCE_MISSION_SOURCE="${PROJECT_SOURCE_DIR}/examples/octorotor_reference/mission.yaml"
  HAMR_REFERENCE_MISSION_INSTALLED="${CMAKE_INSTALL_PREFIX}/${_hamr_reference_mission_dir}/mission.yaml")
install(FILES ${PROJECT_SOURCE_DIR}/examples/octorotor_reference/mission.yaml DESTINATION ${_hamr_reference_mission_dir})
install(FILES ${PROJECT_SOURCE_DIR}/airframes/octo_ppnnppnn.urdf DESTINATION ${CMAKE_INSTALL_DATADIR}/hamr/airframes)
