mechsim_add_gtest(NAME test_core_tree SOURCES test_tree_dynamics.cpp LINK mechsim::core)
