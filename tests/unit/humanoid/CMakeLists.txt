mechsim_add_gtest(NAME humanoid_plugin_tests
  SOURCES components_test.cpp mechanism_test.cpp component_robustness_test.cpp interface_test.cpp messages_test.cpp visuals_test.cpp
  LINK mechsim_humanoid_components)
