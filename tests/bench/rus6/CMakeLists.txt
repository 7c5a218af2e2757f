# rus6 benchmarks (not run by ctest): IK per call, inverse dynamics per call (78x78 and production);
# the scenario's real-time factor is in tests/bench/realtime.
find_package(benchmark REQUIRED)
add_executable(rus6_bench rus6_bench.cpp)
target_link_libraries(rus6_bench PRIVATE mechsim::rus6_model benchmark::benchmark_main mechsim_warnings)
