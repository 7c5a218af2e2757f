mechsim_add_gtest(NAME test_humanoid_model
  SOURCES test_model_and_ik.cpp test_dynamics.cpp test_gait.cpp test_balance.cpp test_forward_dynamics.cpp test_double_support.cpp test_parameter_sets.cpp test_thesis_shapes.cpp test_zyz_form.cpp test_toe_unlock.cpp test_leg_chains.cpp test_closed_loop.cpp
  LINK mechsim::humanoid_model)

# Scenario files run through the real command-line program and plugin.
mechsim_add_gtest(NAME test_humanoid_scenarios SOURCES test_scenarios.cpp LINK mechsim::humanoid_model)
target_compile_definitions(test_humanoid_scenarios PRIVATE
  MECHSIM_BINARY="$<TARGET_FILE:mechsim>" MECHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_humanoid_scenarios mechsim mechsim_plugin_humanoid)
if(TARGET mechsim_plugin_blocks)  # controller.pd22 of the walk scenario
  add_dependencies(test_humanoid_scenarios mechsim_plugin_blocks)
endif()
