# Benchmarks of the core rotation maps and the quintic profile (not run by ctest).
find_package(benchmark REQUIRED)
add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE mechsim::core benchmark::benchmark_main mechsim_warnings)

# SUNDIALS' dense LU against the Eigen one DaeIntegrator uses, through the SUNLinearSolver API.
add_executable(dense_lu_bench dense_lu_bench.cpp)
target_link_libraries(dense_lu_bench PRIVATE mechsim::core SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared
  SUNDIALS::nvecserial_shared benchmark::benchmark_main mechsim_warnings)
