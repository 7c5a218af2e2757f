mechsim_add_gtest(NAME rrrur3_unit_tests
  SOURCES kinematics_test.cpp inverse_kinematics_test.cpp statics_test.cpp closed_loop_test.cpp parameters_test.cpp
  LINK mechsim::rrrur3_model)
target_include_directories(rrrur3_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
mechsim_add_gtest(NAME rrrur3_visuals_tests SOURCES visuals_test.cpp LINK mechsim_rrrur3_components)
