# The host: plugin loading (mechsim::host_plugins), scenarios and the master (mechsim::host), and the
# `mechsim` command-line program. The host never links a model library.

add_library(mechsim_host_plugins STATIC src/plugin_loader.cpp src/plugin_probe.cpp src/writable_by_others.cpp)
add_library(mechsim::host_plugins ALIAS mechsim_host_plugins)
target_include_directories(mechsim_host_plugins PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mechsim_host_plugins
  PUBLIC mechsim::interfaces
  PRIVATE Boost::headers Boost::filesystem ${CMAKE_DL_LIBS} mechsim_warnings)
# The build's own plugin folder is the last entry of the default search path.
target_compile_definitions(mechsim_host_plugins PRIVATE MECHSIM_BUILD_PLUGIN_DIR="${MECHSIM_PLUGIN_DIR}")

# Scenarios, the diagram and its exchange plan, the master and its thread pool, result recording.
add_library(mechsim_host STATIC
  src/scenario.cpp src/strict_yaml.cpp src/diagram.cpp src/exchange_plan.cpp src/islands.cpp src/island_partition.cpp src/thread_choice.cpp
  src/master.cpp src/typed_numbers.cpp src/step_pool.cpp src/csv_writer.cpp src/output_guard.cpp src/plot.cpp src/solver_summary.cpp
  src/yaml_reader.cpp src/sweep.cpp src/sweep_metrics.cpp src/sweep_case.cpp src/sweep_results.cpp src/hdf5_file.cpp)
add_library(mechsim::host ALIAS mechsim_host)
target_link_libraries(mechsim_host PUBLIC mechsim::host_plugins mechsim_fmi_import Threads::Threads
  PRIVATE yaml-cpp PkgConfig::HDF5 mechsim_warnings)

# The `mechsim` program.
add_executable(mechsim
  cli/main.cpp cli/arguments.cpp cli/plugin_options.cpp cli/progress_bar.cpp
  cli/run_command.cpp cli/warning_log.cpp cli/list_command.cpp cli/describe_command.cpp cli/plot_command.cpp cli/export_fmu_command.cpp
  cli/sweep_command.cpp cli/case_processes.cpp cli/slurm_submission.cpp)
target_link_libraries(mechsim PRIVATE mechsim::host mechsim_fmi_export mechsim_warnings)
# export-fmu copies the generic FMU binaries (fmi/) from the build.
add_dependencies(mechsim mechsim_fmu3 mechsim_fmu2)
target_compile_definitions(mechsim PRIVATE MECHSIM_FMU_BINARY_DIR="${MECHSIM_FMU_BINARY_DIR}")

# The conformance kit (mechsim::conformance, mechsim::conformance_fmu) is defined under tests/, which is configured after
# host/, so the choice between the real command and the "not built" one is deferred to the end of
# the top-level directory.
function(mechsim_host_add_conformance_command)
  if(TARGET mechsim::conformance)
    target_sources(mechsim PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/cli/conformance_command.cpp)
    target_link_libraries(mechsim PRIVATE mechsim::conformance mechsim::conformance_fmu)
  else()
    target_sources(mechsim PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/cli/conformance_missing.cpp)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL mechsim_host_add_conformance_command)
