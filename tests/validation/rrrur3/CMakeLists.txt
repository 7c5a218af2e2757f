mechsim_add_gtest(NAME rrrur3_validation_tests
  SOURCES thesis_data_test.cpp thesis_path_test.cpp forward_dynamics_test.cpp
  LINK mechsim::rrrur3_model)
target_include_directories(rrrur3_validation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../unit/rrrur3)

# The scenarios through the host, with the plugins they load.
if(TARGET mechsim::host AND TARGET mechsim_plugin_blocks)
  mechsim_add_gtest(NAME rrrur3_scenario_tests SOURCES scenario_test.cpp LINK mechsim::host)
  add_dependencies(rrrur3_scenario_tests mechsim_plugin_rrrur3 mechsim_plugin_blocks)
  target_compile_definitions(rrrur3_scenario_tests PRIVATE
    MECHSIM_BUILD_PLUGIN_DIR="${MECHSIM_PLUGIN_DIR}" MECHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
