# The plugin SDK: ComponentBase (lifecycle, variables, exception firewall), the GGL DaeModel adapter,
# factories and the export macro.
add_library(mechsim_plugin_sdk STATIC src/component_base.cpp src/ggl_dae_model.cpp src/solver_statistics.cpp)
add_library(mechsim::plugin_sdk ALIAS mechsim_plugin_sdk)
target_include_directories(mechsim_plugin_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mechsim_plugin_sdk PUBLIC mechsim::interfaces mechsim::core Boost::headers PRIVATE mechsim_warnings)
# Linked statically into every plugin: keep its symbols out of the plugins' exported tables.
set_target_properties(mechsim_plugin_sdk PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
