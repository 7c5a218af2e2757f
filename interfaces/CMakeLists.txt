add_library(mechsim_interfaces INTERFACE)
add_library(mechsim::interfaces ALIAS mechsim_interfaces)
target_include_directories(mechsim_interfaces INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(mechsim_interfaces INTERFACE Eigen3::Eigen)
