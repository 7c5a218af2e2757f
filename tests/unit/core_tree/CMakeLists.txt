mechsim_add_gtest(NAME test_core_tree SOURCES test_tree_dynamics.cpp test_body_frame_algorithms.cpp test_argument_sizes.cpp LINK mechsim::core)
