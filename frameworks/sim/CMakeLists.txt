# hamr::sim -- the nonlinear multirotor plant (paper Section 2, eqs. (7)-(19)),
# its fixed-step Boost.Odeint integration, fault injection (Section 7.3), and generic reference trajectories (segments and profiles).
add_library(hamr_sim
  src/multirotor_model.cpp
  src/integrator.cpp
  src/faults.cpp
  src/motor_dynamics.cpp
  src/sensors.cpp
  src/esc_telemetry.cpp
  src/trajectory.cpp)
add_library(hamr::sim ALIAS hamr_sim)
target_include_directories(hamr_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
if(TARGET Boost::headers)
  set(_hamr_sim_boost Boost::headers)
else()
  set(_hamr_sim_boost Boost::boost)
endif()
target_link_libraries(hamr_sim PUBLIC hamr::airframe hamr::core Eigen3::Eigen
                      PRIVATE ${_hamr_sim_boost})
