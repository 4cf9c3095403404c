# An outside project using the installed hamr package (run by
# tests/install/run_install_test.cmake with CMAKE_PREFIX_PATH = the install
# prefix). Its airframe is the PPNNPN hexarotor of hamr's airframes/ (robot
# name hexa_ppnnpn) as hamr_add_airframe(NAME my_hexa): the header must come
# out as hamr/airframes/my_hexa.hpp with namespace hamr::airframes::my_hexa
# (HAMR_SOURCE_DIR gives the data files only: no hamr source is built).
cmake_minimum_required(VERSION 3.25)
project(hamr_consumer LANGUAGES CXX)

find_package(hamr 0.1 CONFIG REQUIRED)

set(hexa_urdf "${HAMR_SOURCE_DIR}/airframes/hexa_ppnnpn.urdf")
hamr_add_airframe(NAME my_hexa URDF "${hexa_urdf}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hamr::airframe::my_hexa hamr::campaign hamr::codegen hamr::autopilot)
target_compile_definitions(consumer PRIVATE
  MY_HEXA_URDF="${hexa_urdf}"
  REFERENCE_MISSION="${HAMR_SOURCE_DIR}/examples/octorotor_reference/mission.yaml"
  REFERENCE_CAMPAIGN="${HAMR_SOURCE_DIR}/examples/octorotor_reference/campaign.yaml")
