# Host benchmarks (not run by ctest): master overhead per step and component, 2-thread speed-up.
find_package(benchmark REQUIRED)
add_executable(host_bench host_bench.cpp)
target_link_libraries(host_bench PRIVATE mechsim::host benchmark::benchmark_main mechsim_warnings)
add_dependencies(host_bench mechsim_plugin_host_fixture)
target_compile_definitions(host_bench PRIVATE MECHSIM_HOST_FIXTURE_DIR="${MECHSIM_HOST_FIXTURE_DIR}")
