mechsim_add_gtest(NAME humanoid_validation_tests
  SOURCES model_and_ik_test.cpp dynamics_test.cpp gait_test.cpp balance_test.cpp forward_dynamics_test.cpp double_support_test.cpp parameter_sets_test.cpp thesis_shapes_test.cpp zyz_form_test.cpp toe_unlock_test.cpp leg_chains_test.cpp closed_loop_test.cpp
  LINK mechsim::humanoid_model)

# Scenario files run through the real command-line program and plugin.
mechsim_add_gtest(NAME humanoid_scenario_tests SOURCES scenarios_test.cpp LINK mechsim::humanoid_model)
target_compile_definitions(humanoid_scenario_tests PRIVATE
  MECHSIM_BINARY="$<TARGET_FILE:mechsim>" MECHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(humanoid_scenario_tests mechsim mechsim_plugin_humanoid)
if(TARGET mechsim_plugin_blocks)  # controller.pd22 of the walk scenario
  add_dependencies(humanoid_scenario_tests mechsim_plugin_blocks)
endif()
