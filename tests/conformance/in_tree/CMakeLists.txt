# Runs the kit over every plugin in the build's plugin folder. The GoogleTest program registers one
# test per plugin file and subject (component kind or mechanism) each time it starts, from the files
# it finds then, so plugins added later are covered without touching this file. (gtest_discover_tests
# would cache the list until this program is rebuilt, and miss new plugins: hence one ctest entry.)
add_executable(conformance_in_tree in_tree_test.cpp)
target_link_libraries(conformance_in_tree PRIVATE mechsim::conformance mechsim::host_plugins GTest::gtest mechsim_warnings)
target_compile_definitions(conformance_in_tree PRIVATE MECHSIM_BUILD_PLUGIN_FOLDER="${MECHSIM_PLUGIN_DIR}")
add_test(NAME conformance.in_tree_plugins COMMAND conformance_in_tree)
set_tests_properties(conformance.in_tree_plugins PROPERTIES ENVIRONMENT "MECHSIM_PLUGIN_DIR=${MECHSIM_PLUGIN_DIR}")
