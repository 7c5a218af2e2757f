mechsim_add_gtest(NAME test_humanoid_model
  SOURCES test_model_and_ik.cpp test_dynamics.cpp test_gait.cpp test_balance.cpp
  LINK mechsim::humanoid_model)
