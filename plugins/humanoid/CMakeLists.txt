# The humanoid plugin (humanoid.ik, humanoid.inverse_dynamics, humanoid.plant, trajectory.gait and
# the Mechanism). The components are a static library of their own so that tests can instantiate
# them directly; the plugin adds only the descriptor.
file(GLOB humanoid_components_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM humanoid_components_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/plugin.cpp)
add_library(mechsim_humanoid_components STATIC ${humanoid_components_sources})
target_include_directories(mechsim_humanoid_components PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mechsim_humanoid_components PUBLIC mechsim::plugin_sdk mechsim::humanoid_model
                      PRIVATE mechsim_warnings)
# Linked into a plugin: keep its symbols out of the plugin's exports.
set_target_properties(mechsim_humanoid_components PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)

mechsim_add_plugin(NAME humanoid SOURCES src/plugin.cpp LINK mechsim_humanoid_components)
