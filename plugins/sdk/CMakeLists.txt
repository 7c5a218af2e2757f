# The plugin SDK: ComponentBase (lifecycle, variables, exception firewall) and the export macro.
add_library(mechsim_plugin_sdk STATIC src/component_base.cpp)
add_library(mechsim::plugin_sdk ALIAS mechsim_plugin_sdk)
target_include_directories(mechsim_plugin_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mechsim_plugin_sdk PUBLIC mechsim::interfaces Boost::headers PRIVATE mechsim_warnings)
