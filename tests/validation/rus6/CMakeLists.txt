mechsim_add_gtest(NAME rus6_validation_tests
  SOURCES trajectory_test.cpp ik_validation_test.cpp id_validation_test.cpp fd_validation_test.cpp
  LINK mechsim::rus6_model)
