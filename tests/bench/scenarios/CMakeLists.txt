# Scenario benchmarks (not run by ctest): one-thread against two-thread wall time of shipped
# scenarios through the host, with the load-balance bound. Needs the plugins the scenarios use.
if(TARGET mechsim::host AND TARGET mechsim_plugin_blocks AND TARGET mechsim_plugin_rus6 AND TARGET mechsim_plugin_rrrur3)
  find_package(benchmark REQUIRED)
  add_executable(scenario_threads_bench scenario_threads_bench.cpp)
  target_link_libraries(scenario_threads_bench PRIVATE mechsim::host benchmark::benchmark_main mechsim_warnings)
  add_dependencies(scenario_threads_bench mechsim_plugin_blocks mechsim_plugin_rus6 mechsim_plugin_rrrur3)
  target_compile_definitions(scenario_threads_bench PRIVATE MECHSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
else()
  message(STATUS "scenario_threads_bench skipped: needs the host and the blocks, rus6 and rrrur3 plugins")
endif()
