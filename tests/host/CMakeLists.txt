# Host tests: plugin loading, scenario errors, the master, the CLI. They use the fixture plugins in
# fixtures/ (their own folders) and, where present, the real blocks plugin from the build.
set(MECHSIM_HOST_FIXTURE_DIR ${CMAKE_BINARY_DIR}/tests/host/plugins CACHE INTERNAL "host fixture plugin folder")
set(MECHSIM_HOST_BROKEN_DIR ${CMAKE_BINARY_DIR}/tests/host/broken-plugins CACHE INTERNAL "broken plugin folder")
set(MECHSIM_HOST_CRASHING_DIR ${CMAKE_BINARY_DIR}/tests/host/crashing-plugins CACHE INTERNAL "plugins that crash loading")
set(MECHSIM_HOST_HANGING_DIR ${CMAKE_BINARY_DIR}/tests/host/hanging-plugins CACHE INTERNAL "a plugin that hangs loading")
set(MECHSIM_HOST_MISBEHAVING_DIR ${CMAKE_BINARY_DIR}/tests/host/misbehaving-plugins CACHE INTERNAL "a component that crashes or hangs when asked")
add_subdirectory(fixtures)

set(sources plugin_loader_test.cpp scenario_errors_test.cpp scenario_parameters_test.cpp master_test.cpp csv_writer_test.cpp
  islands_test.cpp island_partition_test.cpp thread_choice_test.cpp step_pool_test.cpp plot_test.cpp cli_test.cpp
  isolation_test.cpp sweep_file_test.cpp sweep_cases_test.cpp sweep_metrics_test.cpp sweep_cli_test.cpp)
if(TARGET mechsim_plugin_blocks)
  list(APPEND sources blocks_scenario_test.cpp)
endif()
if(TARGET mechsim_plugin_blocks AND TARGET mechsim_plugin_rus6)
  list(APPEND sources rus6_loops_test.cpp rus6_isolation_test.cpp)
endif()
if(TARGET mechsim_plugin_rus6 AND TARGET mechsim_plugin_rrrur3)
  list(APPEND sources task_space_ports_test.cpp)
endif()
mechsim_add_gtest(NAME host_tests SOURCES ${sources} LINK mechsim::host PkgConfig::HDF5)
add_dependencies(host_tests mechsim_host_fixtures mechsim mechsim_fmu3 mechsim_fmu2)  # the CLI tests export FMUs
if(TARGET mechsim_plugin_blocks)
  add_dependencies(host_tests mechsim_plugin_blocks)
endif()
if(TARGET mechsim_plugin_blocks AND TARGET mechsim_plugin_rus6)
  add_dependencies(host_tests mechsim_plugin_rus6)
endif()
if(TARGET mechsim_plugin_rus6 AND TARGET mechsim_plugin_rrrur3)
  add_dependencies(host_tests mechsim_plugin_rus6 mechsim_plugin_rrrur3)
endif()
target_include_directories(host_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(host_tests PRIVATE
  MECHSIM_HOST_FIXTURE_DIR="${MECHSIM_HOST_FIXTURE_DIR}"
  MECHSIM_HOST_BROKEN_DIR="${MECHSIM_HOST_BROKEN_DIR}"
  MECHSIM_HOST_CRASHING_DIR="${MECHSIM_HOST_CRASHING_DIR}"
  MECHSIM_HOST_HANGING_DIR="${MECHSIM_HOST_HANGING_DIR}"
  MECHSIM_HOST_MISBEHAVING_DIR="${MECHSIM_HOST_MISBEHAVING_DIR}"
  MECHSIM_BUILD_PLUGIN_DIR="${MECHSIM_PLUGIN_DIR}"
  MECHSIM_BINARY="$<TARGET_FILE:mechsim>"
  MECHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The replay page in headless Chromium (skips if chromium is absent): the host, the in-tree plugins
# and the slider-crank example's plugin (the conformance kit's correct fixture).
if(TARGET mechsim_replay_template AND TARGET mechsim_plugin_blocks AND TARGET mechsim_plugin_rus6
   AND TARGET mechsim_plugin_rrrur3 AND TARGET mechsim_plugin_humanoid AND TARGET mechsim_plugin_conformance_fixture_correct)
  find_package(ZLIB REQUIRED)
  add_executable(replay_browser_tests replay/replay_browser_test.cpp replay/headless_chromium.cpp replay/png_image.cpp)
  target_link_libraries(replay_browser_tests PRIVATE GTest::gtest_main mechsim_test_support mechsim_warnings mechsim::host ZLIB::ZLIB)
  target_compile_definitions(replay_browser_tests PRIVATE MECHSIM_BINARY="$<TARGET_FILE:mechsim>"
    MECHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MECHSIM_SLIDER_CRANK_PLUGIN="$<TARGET_FILE:mechsim_plugin_conformance_fixture_correct>")
  add_dependencies(replay_browser_tests mechsim mechsim_plugin_blocks mechsim_plugin_rus6 mechsim_plugin_rrrur3
    mechsim_plugin_humanoid mechsim_plugin_conformance_fixture_correct)
  gtest_discover_tests(replay_browser_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
# `mechsim sweep --slurm` on a one-node Slurm cluster the script starts on localhost (skipped, exit 77,
# only when slurm-wlm or munge is not installed).
add_test(NAME SweepSlurm.ArrayOfThreeTasksMatchesTheLocalRun
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/sweep_slurm_test.sh $<TARGET_FILE:mechsim> ${MECHSIM_HOST_FIXTURE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(SweepSlurm.ArrayOfThreeTasksMatchesTheLocalRun PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE)
