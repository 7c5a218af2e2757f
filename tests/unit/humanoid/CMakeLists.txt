mechsim_add_gtest(NAME test_humanoid_plugin
  SOURCES test_components.cpp test_mechanism.cpp test_component_robustness.cpp test_interface.cpp test_messages.cpp test_visuals.cpp
  LINK mechsim_humanoid_components)
