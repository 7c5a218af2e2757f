# FMI benchmarks (not run by ctest): export time of `mechsim export-fmu`.
find_package(benchmark REQUIRED)
add_executable(fmi_bench fmi_bench.cpp)
target_link_libraries(fmi_bench PRIVATE mechsim_fmi_export benchmark::benchmark_main mechsim_warnings)
add_dependencies(fmi_bench mechsim_fmu3 mechsim_fmu2 mechsim_plugin_rus6)
target_compile_definitions(fmi_bench PRIVATE MECHSIM_FMU_BINARY_DIR="${MECHSIM_FMU_BINARY_DIR}")
