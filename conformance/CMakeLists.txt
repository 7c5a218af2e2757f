# The plugin conformance kit: a library of checks (mechsim::conformance), the `mechsim conformance`
# command body (runCli) and a stand-alone runner program, mechsim-conformance.
add_library(mechsim_conformance STATIC
  src/behaviour_checks.cpp src/cli.cpp src/component_harness.cpp src/description_check.cpp
  src/dynamics_checks.cpp src/feedthrough_check.cpp src/getters_check.cpp src/ik_checks.cpp src/invalid_values_check.cpp src/isolation.cpp src/junit.cpp
  src/lifecycle_check.cpp src/long_horizon_check.cpp src/mechanism_support.cpp src/metadata_check.cpp src/runner.cpp src/si_units.cpp src/step_honoured_check.cpp)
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

# The FMU checks (mechsim-conformance and `mechsim conformance` take FILE.fmu): the plugin kit's
# component checks through the host's FMU importer, and the standard's rules for the archive,
# modelDescription.xml and the binary. A library of its own, so the installed plugin kit keeps its
# dependencies.
add_library(mechsim_conformance_fmu STATIC
  src/fmu/fmu_archive_check.cpp src/fmu/fmu_binary_checks.cpp src/fmu/fmu_call_checks.cpp src/fmu/fmu_runner.cpp
  src/fmu/fmu_structure_check.cpp src/fmu/fmu_units_check.cpp src/fmu/fmu_variable_checks.cpp src/fmu/fmu_xml.cpp)
add_library(mechsim::conformance_fmu ALIAS mechsim_conformance_fmu)
target_include_directories(mechsim_conformance_fmu PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mechsim_conformance_fmu
  PUBLIC mechsim::conformance
  PRIVATE mechsim_fmi_import mechsim_fmi_common PkgConfig::LIBZIP tinyxml2::tinyxml2 ${CMAKE_DL_LIBS} mechsim_warnings)
target_link_libraries(mechsim_conformance_runner PRIVATE mechsim::conformance_fmu)
