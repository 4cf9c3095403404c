hamr_add_gtest(reliability_test
  SOURCES structure_function_test.cpp decision_diagram_test.cpp rbd_test.cpp load_rate_signal_test.cpp component_reliability_test.cpp allocation_test.cpp
  LIBS hamr::reliability hamr::bdd hamr_test_support)
