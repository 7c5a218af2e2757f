# plugins/rus6: the rus6 model as components (rus6.ik, rus6.inverse_dynamics, rus6.plant) and as a
# Mechanism. The components are also a static library so tests can create them directly.
add_library(mechsim_rus6_components STATIC
  src/parameter_table.cpp src/rus6_component.cpp src/ik_component.cpp src/inverse_dynamics_component.cpp src/plant_component.cpp
  src/rus6_mechanism.cpp)
target_include_directories(mechsim_rus6_components PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mechsim_rus6_components PUBLIC mechsim::plugin_sdk mechsim::rus6_model PRIVATE mechsim_warnings)
set_target_properties(mechsim_rus6_components PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
mechsim_add_plugin(NAME rus6 SOURCES src/plugin.cpp LINK mechsim_rus6_components)
