# mechsim_add_plugin(NAME <name> SOURCES <src>... [LINK <targets>...])
# Builds a mechsim plugin: a shared library with hidden symbols, exporting only the entry point,
# written to the plugin folder the host searches. The target is mechsim_plugin_<name>, also known as
# mechsim::<name>_plugin (as a mechanism's mathematics is mechsim::<name>_model).
function(mechsim_add_plugin)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LINK" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_SOURCES)
    message(FATAL_ERROR "mechsim_add_plugin: NAME and SOURCES are required")
  endif()
  set(target mechsim_plugin_${ARG_NAME})
  add_library(${target} MODULE ${ARG_SOURCES})
  add_library(mechsim::${ARG_NAME}_plugin ALIAS ${target})
  target_link_libraries(${target} PRIVATE mechsim::plugin_sdk ${ARG_LINK})
  if(TARGET mechsim_warnings)
    target_link_libraries(${target} PRIVATE mechsim_warnings)
  endif()
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME mechsim_${ARG_NAME}
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${MECHSIM_PLUGIN_DIR})
endfunction()
