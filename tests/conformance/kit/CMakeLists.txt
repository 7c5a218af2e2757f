# The plugin conformance kit: a library of checks (mechsim::conformance), the `mechsim conformance`
# command body (runCli) and a stand-alone runner program, mechsim-conformance.
add_library(mechsim_conformance STATIC
  src/behaviour_checks.cpp src/cli.cpp src/component_harness.cpp src/description_check.cpp
  src/dynamics_checks.cpp src/ik_checks.cpp src/invalid_values_check.cpp src/isolation.cpp src/junit.cpp
  src/lifecycle_check.cpp src/mechanism_support.cpp src/metadata_check.cpp src/runner.cpp src/si_units.cpp)
add_library(mechsim::conformance ALIAS mechsim_conformance)
set_target_properties(mechsim_conformance PROPERTIES EXPORT_NAME conformance)
target_include_directories(mechsim_conformance PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mechsim_conformance
  PUBLIC mechsim::interfaces
  PRIVATE mechsim::host_plugins mechsim::core Threads::Threads mechsim_warnings)

add_executable(mechsim_conformance_runner src/main.cpp)
set_target_properties(mechsim_conformance_runner PROPERTIES OUTPUT_NAME mechsim-conformance)
target_link_libraries(mechsim_conformance_runner PRIVATE mechsim::conformance mechsim_warnings)
