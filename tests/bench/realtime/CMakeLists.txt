# Real-time factor and IDA counters of the shipped plant scenarios through the host (not run by ctest).
find_package(benchmark REQUIRED)
add_executable(realtime_bench realtime_bench.cpp)
target_link_libraries(realtime_bench PRIVATE mechsim::host benchmark::benchmark_main mechsim_warnings)
add_dependencies(realtime_bench mechsim_plugin_blocks mechsim_plugin_rus6 mechsim_plugin_rrrur3 mechsim_plugin_humanoid)
target_compile_definitions(realtime_bench PRIVATE MECHSIM_BUILD_PLUGIN_DIR="${MECHSIM_PLUGIN_DIR}"
                           MECHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
