hamr_add_gtest(config_test
  SOURCES field_list_test.cpp
  LIBS hamr::config)
