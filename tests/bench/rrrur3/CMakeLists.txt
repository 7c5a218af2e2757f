# rrrur3 benchmarks (not run by ctest): IK per call (default branch, all branches), statics and
# inverse dynamics per call (78x78, reduced, multiplier form), forward accelerations, and the
# real-time factor of scenarios/rrrur3_trocar.yaml (1 ms step) through the host.
find_package(benchmark REQUIRED)
add_executable(rrrur3_bench rrrur3_bench.cpp)
target_link_libraries(rrrur3_bench PRIVATE mechsim::rrrur3 mechsim::host benchmark::benchmark_main mechsim_warnings)
add_dependencies(rrrur3_bench mechsim_plugin_rrrur3)
if(TARGET mechsim_plugin_blocks)
  add_dependencies(rrrur3_bench mechsim_plugin_blocks)
endif()
target_compile_definitions(rrrur3_bench PRIVATE MECHSIM_BUILD_PLUGIN_DIR="${MECHSIM_PLUGIN_DIR}"
                           MECHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
