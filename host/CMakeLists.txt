# The host: plugin loading (mechsim::host_plugins), scenarios and the master (mechsim::host), and the
# `mechsim` command-line program. The host never links a model library.

add_library(mechsim_host_plugins STATIC src/plugin_loader.cpp)
add_library(mechsim::host_plugins ALIAS mechsim_host_plugins)
target_include_directories(mechsim_host_plugins PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mechsim_host_plugins
  PUBLIC mechsim::interfaces
  PRIVATE Boost::headers Boost::filesystem ${CMAKE_DL_LIBS} mechsim_warnings)
# The build's own plugin folder is the last entry of the default search path.
target_compile_definitions(mechsim_host_plugins PRIVATE MECHSIM_BUILD_PLUGIN_DIR="${MECHSIM_PLUGIN_DIR}")
