# The rrrur3 plugin: rrrur3.ik, rrrur3.inverse_dynamics, rrrur3.plant and the Mechanism contract.
# Components are a static library so tests can create them directly; the plugin adds the descriptor.
add_library(mechsim_rrrur3_components STATIC
  src/parameter_table.cpp src/rrrur3_component.cpp src/ik_component.cpp src/inverse_dynamics_component.cpp src/plant_component.cpp
  src/rrrur3_mechanism.cpp)
target_include_directories(mechsim_rrrur3_components PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mechsim_rrrur3_components PUBLIC mechsim::plugin_sdk mechsim::rrrur3_model PRIVATE mechsim_warnings)
set_target_properties(mechsim_rrrur3_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

mechsim_add_plugin(NAME rrrur3 SOURCES src/plugin.cpp LINK mechsim_rrrur3_components)
