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

# The shared-memory channel and messages between the host and mechsim-worker, which runs an
# isolated component in a process of its own (src/isolated_component.hpp).
add_library(mechsim_host_channel STATIC src/shared_channel.cpp src/worker_protocol.cpp)
target_include_directories(mechsim_host_channel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mechsim_host_channel PUBLIC mechsim::interfaces PRIVATE mechsim_warnings)
add_executable(mechsim-worker worker/main.cpp worker/component_server.cpp)
target_link_libraries(mechsim-worker PRIVATE mechsim_host_channel mechsim::host_plugins mechsim_fmi_import mechsim_warnings)

# Scenarios, the diagram and its exchange plan, the master and its thread pool, result recording.
add_library(mechsim_host STATIC
  src/scenario.cpp src/strict_yaml.cpp src/diagram.cpp src/exchange_plan.cpp src/islands.cpp src/island_partition.cpp src/thread_choice.cpp
  src/master.cpp src/typed_numbers.cpp src/step_pool.cpp src/csv_writer.cpp src/output_guard.cpp src/plot.cpp src/plot_ports.cpp src/gnuplot_text.cpp src/sweep_plot.cpp src/solver_summary.cpp
  src/isolated_component.cpp src/csv_fields.cpp src/result_table.cpp src/replay_setup.cpp src/replay_page.cpp
  src/yaml_reader.cpp src/sweep.cpp src/sweep_metrics.cpp src/sweep_case.cpp src/sweep_results.cpp src/hdf5_file.cpp)
add_library(mechsim::host ALIAS mechsim_host)
target_link_libraries(mechsim_host PUBLIC mechsim::host_plugins mechsim_fmi_import Threads::Threads
  PRIVATE yaml-cpp PkgConfig::HDF5 mechsim_host_channel mechsim_warnings)
# The worker program of isolated components, if none is found next to the running program.
target_compile_definitions(mechsim_host PRIVATE MECHSIM_WORKER_BINARY="$<TARGET_FILE:mechsim-worker>")
add_dependencies(mechsim_host mechsim-worker)

# The replay page of `mechsim animate`: three.js (pinned in replay/package-lock.json) bundled with
# replay/replay.js by esbuild, inlined into replay/page.html and compiled in. node_modules lives in
# the build folder (npm ci needs the npm registry once per build folder). Without npm the program
# is built without the page and `mechsim animate` says so.
find_program(MECHSIM_NPM npm)
find_program(MECHSIM_NPX npx)
if(MECHSIM_NPM AND MECHSIM_NPX)
  set(replay_src ${CMAKE_CURRENT_SOURCE_DIR}/replay)
  set(replay_dir ${CMAKE_CURRENT_BINARY_DIR}/replay)
  file(MAKE_DIRECTORY ${replay_dir})
  add_custom_command(OUTPUT ${replay_dir}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E copy ${replay_src}/package.json ${replay_src}/package-lock.json ${replay_dir}
    COMMAND ${MECHSIM_NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${replay_dir}
    DEPENDS ${replay_src}/package.json ${replay_src}/package-lock.json
    COMMENT "npm ci: three.js and esbuild for the replay page")
  add_custom_command(OUTPUT ${replay_dir}/replay_template.cpp
    COMMAND ${CMAKE_COMMAND} -E copy ${replay_src}/replay.js ${replay_dir}
    COMMAND ${MECHSIM_NPX} --no-install esbuild replay.js --bundle --minify --format=iife --log-level=warning
            --outfile=bundle.js
    COMMAND ${CMAKE_COMMAND} -DPAGE=${replay_src}/page.html -DBUNDLE=${replay_dir}/bundle.js
            -DOUT=${replay_dir}/replay_template.cpp -P ${replay_src}/inline.cmake
    WORKING_DIRECTORY ${replay_dir}
    DEPENDS ${replay_dir}/node_modules/.package-lock.json ${replay_src}/replay.js ${replay_src}/page.html
            ${replay_src}/inline.cmake
    COMMENT "Bundling the replay page (three.js + replay.js)")
  # Generated: one string literal longer than -Wpedantic's 64 KiB, so without mechsim_warnings.
  add_library(mechsim_replay_template STATIC ${replay_dir}/replay_template.cpp)
  target_link_libraries(mechsim_host PRIVATE mechsim_replay_template)
  target_compile_definitions(mechsim_host PRIVATE MECHSIM_REPLAY_PAGE)
else()
  message(STATUS "npm not found: mechsim is built without the replay page of `mechsim animate`")
endif()

# The `mechsim` program.
add_executable(mechsim
  cli/main.cpp cli/arguments.cpp cli/plugin_options.cpp cli/progress_bar.cpp
  cli/run_command.cpp cli/warning_log.cpp cli/list_command.cpp cli/describe_command.cpp cli/plot_command.cpp cli/animate_command.cpp cli/export_fmu_command.cpp
  cli/sweep_command.cpp cli/case_processes.cpp cli/slurm_submission.cpp)
target_link_libraries(mechsim PRIVATE mechsim::host mechsim_fmi_export mechsim_warnings)
# export-fmu copies the generic FMU binaries (fmi/) from the build; they are built with everything
# (and mechsim_runtime), not with the `mechsim` target alone, so the demo does not wait for them.
target_compile_definitions(mechsim PRIVATE MECHSIM_FMU_BINARY_DIR="${MECHSIM_FMU_BINARY_DIR}")

# `mechsim conformance` is the conformance kit's command (conformance/, mechsim::conformance).
target_sources(mechsim PRIVATE cli/conformance_command.cpp)
target_link_libraries(mechsim PRIVATE mechsim::conformance mechsim::conformance_fmu)
