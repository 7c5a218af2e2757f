# Benchmarks of the core rotation maps and the quintic profile (not run by ctest).
find_package(benchmark REQUIRED)
add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE mechsim::core benchmark::benchmark_main mechsim_warnings)
