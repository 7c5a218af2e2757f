mechsim_add_gtest(NAME test_humanoid_plugin
  SOURCES test_components.cpp test_mechanism.cpp
  LINK mechsim_humanoid_components)
