# The SDK end to end: install mechsim into a temporary prefix, build examples/slider_crank against it
# in a separate build tree, run the kit on it (the example's own ctest, linking the installed
# mechsim::conformance) and run its scenario in the host.
set(flags "")
if(MECHSIM_SANITIZE)  # the installed libraries are instrumented: the example must be too
  set(flags "-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
add_test(NAME conformance.sdk_external_plugin
  COMMAND ${CMAKE_COMMAND}
    -DMECHSIM_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/slider_crank
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DEXTRA_FLAGS=${flags}
    -DMECHSIM_EXE=$<$<TARGET_EXISTS:mechsim>:$<TARGET_FILE:mechsim>>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/external_plugin_test.cmake)
set_tests_properties(conformance.sdk_external_plugin PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
