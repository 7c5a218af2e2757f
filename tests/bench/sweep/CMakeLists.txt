# `mechsim sweep` throughput (not run by ctest): cases per second with 1 and 2 jobs, against the same
# cases run one after the other with `mechsim run`.
if(TARGET mechsim_plugin_rus6 AND TARGET mechsim_plugin_blocks)
  find_package(benchmark REQUIRED)
  add_executable(sweep_bench sweep_bench.cpp)
  target_link_libraries(sweep_bench PRIVATE benchmark::benchmark_main mechsim_warnings)
  add_dependencies(sweep_bench mechsim mechsim_plugin_rus6 mechsim_plugin_blocks)
  target_compile_definitions(sweep_bench PRIVATE MECHSIM_BINARY="$<TARGET_FILE:mechsim>" MECHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
