# rrrur3 benchmarks (not run by ctest): IK per call (default branch, all branches), statics and
# inverse dynamics per call (78x78, reduced, multiplier form) and forward accelerations; the
# scenarios' real-time factors are in tests/bench/realtime.
find_package(benchmark REQUIRED)
add_executable(rrrur3_bench rrrur3_bench.cpp)
target_link_libraries(rrrur3_bench PRIVATE mechsim::rrrur3_model benchmark::benchmark_main mechsim_warnings)
