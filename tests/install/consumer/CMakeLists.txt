# An outside project using the installed hamr package (run by
# tests/install/run_install_test.cmake with CMAKE_PREFIX_PATH = the install
# prefix). Its airframe is the PPNNPN hexarotor of hamr's airframes/ renamed
# my_hexa (HAMR_SOURCE_DIR gives the data files only: no hamr source is built).
cmake_minimum_required(VERSION 3.25)
project(hamr_consumer LANGUAGES CXX)

find_package(hamr 0.1 CONFIG REQUIRED)

file(READ "${HAMR_SOURCE_DIR}/airframes/hexa_ppnnpn.urdf" urdf)
string(REPLACE "<robot name=\"hexa_ppnnpn\">" "<robot name=\"my_hexa\">" urdf "${urdf}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/my_hexa.urdf" "${urdf}")
hamr_add_airframe(NAME my_hexa URDF "${CMAKE_CURRENT_BINARY_DIR}/my_hexa.urdf")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hamr::airframe::my_hexa hamr::campaign hamr::codegen hamr::autopilot)
target_compile_definitions(consumer PRIVATE
  MY_HEXA_URDF="${CMAKE_CURRENT_BINARY_DIR}/my_hexa.urdf"
  REFERENCE_MISSION="${HAMR_SOURCE_DIR}/examples/octorotor_reference/mission.yaml"
  REFERENCE_CAMPAIGN="${HAMR_SOURCE_DIR}/examples/octorotor_reference/campaign.yaml")
