# Calibration of the load normalisation of (36) against Table 2's nominal row.
add_executable(calibrate calibrate.cpp)
target_link_libraries(calibrate PRIVATE hamr::mission)
