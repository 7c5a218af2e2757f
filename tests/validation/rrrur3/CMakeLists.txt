mechsim_add_gtest(NAME rrrur3_validation_tests
  SOURCES thesis_data_test.cpp thesis_path_test.cpp forward_dynamics_test.cpp
  LINK mechsim::rrrur3)
target_include_directories(rrrur3_validation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../unit/rrrur3)
