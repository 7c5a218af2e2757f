# The blocks plugin (trajectory.quintic, controller.pd<N>, tracking.pose_error). The components are a
# static library of their own so that tests can instantiate them directly; the plugin adds only the
# descriptor.
add_library(mechsim_blocks_components STATIC src/quintic_trajectory.cpp src/pd_controller.cpp src/pose_error.cpp)
target_include_directories(mechsim_blocks_components PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mechsim_blocks_components PUBLIC mechsim::plugin_sdk mechsim::core PRIVATE mechsim_warnings)
# Linked into a plugin: keep its symbols out of the plugin's exports.
set_target_properties(mechsim_blocks_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

mechsim_add_plugin(NAME blocks SOURCES src/plugin.cpp LINK mechsim_blocks_components)
