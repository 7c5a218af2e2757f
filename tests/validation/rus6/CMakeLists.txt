mechsim_add_gtest(NAME rus6_validation_tests
  SOURCES trajectory_test.cpp ik_validation_test.cpp id_validation_test.cpp fd_validation_test.cpp
  LINK mechsim::rus6_model)
# The tracking scenario through the `mechsim` program, when the host and both plugins are built.
if(TARGET mechsim AND TARGET mechsim_plugin_blocks AND TARGET mechsim_plugin_rus6)
  mechsim_add_gtest(NAME rus6_scenario_tests SOURCES scenario_test.cpp LINK mechsim::rus6_model)
  add_dependencies(rus6_scenario_tests mechsim mechsim_plugin_blocks mechsim_plugin_rus6)
  target_compile_definitions(rus6_scenario_tests PRIVATE MECHSIM_CLI="$<TARGET_FILE:mechsim>"
    RUS6_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endif()
# rus6.md §10 test 22 closed loop: 2 × 10 s of 1 ms steps, in its own executable so ctest runs it alongside.
mechsim_add_gtest(NAME rus6_closed_loop_tests SOURCES closed_loop_test.cpp LINK mechsim::rus6_model)
