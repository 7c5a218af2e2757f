# Runs the kit over every plugin in the build's plugin folder, one GoogleTest per plugin and subject
# (component kind or mechanism). Tests are discovered when ctest runs (PRE_TEST), by listing the
# plugin folder then, so plugins added later are covered without touching this file.
add_executable(conformance_in_tree in_tree_test.cpp)
target_link_libraries(conformance_in_tree PRIVATE mechsim::conformance mechsim::host_plugins GTest::gtest mechsim_warnings)
target_compile_definitions(conformance_in_tree PRIVATE MECHSIM_BUILD_PLUGIN_FOLDER="${MECHSIM_PLUGIN_DIR}")
gtest_discover_tests(conformance_in_tree DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 TEST_PREFIX "conformance."
  PROPERTIES ENVIRONMENT "MECHSIM_PLUGIN_DIR=${MECHSIM_PLUGIN_DIR}")
