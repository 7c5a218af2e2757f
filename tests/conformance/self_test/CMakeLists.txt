# The kit's own tests: every broken fixture is rejected by exactly the check meant for it, the
# correct one passes everything, and the command line behaves.
mechsim_add_gtest(NAME conformance_self_test SOURCES self_test.cpp cli_test.cpp LINK mechsim::conformance)
target_compile_definitions(conformance_self_test PRIVATE
  MECHSIM_FIXTURE_DIR="$<TARGET_FILE_DIR:mechsim_plugin_conformance_fixture_correct>")
add_dependencies(conformance_self_test mechsim_conformance_fixtures)
