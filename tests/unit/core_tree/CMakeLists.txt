mechsim_add_gtest(NAME test_core_tree SOURCES test_tree_dynamics.cpp test_body_frame_algorithms.cpp LINK mechsim::core)
