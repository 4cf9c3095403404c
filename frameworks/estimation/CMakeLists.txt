# hamr::estimation -- what the flight stack infers from its sensors: the state
# estimator that feeds the controller and the model-based rotor-fault detector
# (residual of the measured wrench against the compiled wrench map) and the
# ESC-telemetry speed detector.
add_library(hamr_estimation
  src/state_estimator.cpp
  src/diagnosis.cpp
  src/fixed_delay_detector.cpp
  src/residual_detector.cpp
  src/rpm_detector.cpp)
add_library(hamr::estimation ALIAS hamr_estimation)
target_include_directories(hamr_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
if(TARGET Boost::headers)
  set(_hamr_estimation_boost Boost::headers)
else()
  set(_hamr_estimation_boost Boost::boost)
endif()
target_link_libraries(hamr_estimation PUBLIC hamr::sim hamr::airframe hamr::core Eigen3::Eigen
                      PRIVATE hamr::control ${_hamr_estimation_boost})
target_compile_features(hamr_estimation PUBLIC cxx_std_20)
