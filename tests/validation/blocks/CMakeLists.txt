# Validation of the blocks plugin: the trajectory block against the RUS thesis Appendix B tables,
# the PD law, the pose tracking error, and the built plugin loaded through Boost.DLL.
mechsim_add_gtest(NAME blocks_validation_tests
  SOURCES trajectory_tables_test.cpp trajectory_rates_test.cpp pd_controller_test.cpp pose_error_test.cpp
    plugin_load_test.cpp
  LINK mechsim_blocks_components mechsim::core Boost::filesystem ${CMAKE_DL_LIBS})
add_dependencies(blocks_validation_tests mechsim_plugin_blocks)
