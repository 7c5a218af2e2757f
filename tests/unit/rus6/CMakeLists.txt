mechsim_add_gtest(NAME rus6_unit_tests
  SOURCES parameters_test.cpp ik_unit_test.cpp id_unit_test.cpp fd_unit_test.cpp singularity_report_test.cpp
  LINK mechsim::rus6_model)
target_include_directories(rus6_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../validation/rus6)
mechsim_add_gtest(NAME rus6_plugin_tests SOURCES plugin_test.cpp visuals_test.cpp LINK mechsim_rus6_components)
target_include_directories(rus6_plugin_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../validation/rus6)
