# FMI benchmarks (not run by ctest): export time of `mechsim export-fmu`.
find_package(benchmark REQUIRED)
add_executable(fmi_bench fmi_bench.cpp)
target_link_libraries(fmi_bench PRIVATE mechsim_fmi_export benchmark::benchmark_main mechsim_warnings)
add_dependencies(fmi_bench mechsim_fmu3 mechsim_fmu2 mechsim_plugin_rus6)
target_compile_definitions(fmi_bench PRIVATE MECHSIM_FMU_BINARY_DIR="${MECHSIM_FMU_BINARY_DIR}")

# Per-step cost of imported FMUs against the native kinds (fmi_import_bench.cpp).
add_executable(fmi_import_bench fmi_import_bench.cpp)
target_include_directories(fmi_import_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/fmi)
target_link_libraries(fmi_import_bench PRIVATE mechsim::host mechsim_fmi_export benchmark::benchmark_main mechsim_warnings)
add_dependencies(fmi_import_bench mechsim_fmu3 mechsim_fmu2 mechsim_plugin_rus6 mechsim_plugin_blocks)
target_compile_definitions(fmi_import_bench PRIVATE MECHSIM_FMU_BINARY_DIR="${MECHSIM_FMU_BINARY_DIR}"
  MECHSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
