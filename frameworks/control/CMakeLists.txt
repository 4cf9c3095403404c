# hamr::control -- Riccati solver, zero-order-hold discretisation, discrete LQR and the
# paper's cascade LQR controller (Salazar et al. 2020, Section 3), the incremental
# (INDI) inner loop and its stability condition.
add_library(hamr_control
  src/dare.cpp
  src/discretize.cpp
  src/lqr.cpp
  src/cascade_controller.cpp
  src/butterworth_lowpass.cpp
  src/incremental_inversion.cpp
  src/indi_stability.cpp)
add_library(hamr::control ALIAS hamr_control)
target_include_directories(hamr_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hamr_control PUBLIC hamr::core hamr::allocation Eigen3::Eigen)
target_compile_features(hamr_control PUBLIC cxx_std_20)
