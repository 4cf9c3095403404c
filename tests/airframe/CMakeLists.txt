hamr_add_gtest(airframe_test
  SOURCES urdf_loader_test.cpp urdf_loader_errors_test.cpp airframe_files_test.cpp
  LIBS hamr::airframe Eigen3::Eigen hamr_test_files)
