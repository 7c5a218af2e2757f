# Host benchmarks (not run by ctest): master overhead per step and component, 2-thread speed-up;
# the overhead of isolated components.
find_package(benchmark REQUIRED)
add_executable(host_bench host_bench.cpp)
target_link_libraries(host_bench PRIVATE mechsim::host benchmark::benchmark_main mechsim_warnings)
add_dependencies(host_bench mechsim_plugin_host_fixture)
target_compile_definitions(host_bench PRIVATE MECHSIM_HOST_FIXTURE_DIR="${MECHSIM_HOST_FIXTURE_DIR}")

# Isolated components against the same in the host's process (with rus6_tracking.yaml when the
# plugins it uses are built).
add_executable(isolation_bench isolation_bench.cpp)
target_link_libraries(isolation_bench PRIVATE mechsim::host benchmark::benchmark_main mechsim_warnings)
add_dependencies(isolation_bench mechsim_plugin_host_fixture)
target_compile_definitions(isolation_bench PRIVATE MECHSIM_HOST_FIXTURE_DIR="${MECHSIM_HOST_FIXTURE_DIR}")
if(TARGET mechsim_plugin_blocks AND TARGET mechsim_plugin_rus6)
  add_dependencies(isolation_bench mechsim_plugin_blocks mechsim_plugin_rus6)
  target_compile_definitions(isolation_bench PRIVATE MECHSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
else()
  message(STATUS "isolation_bench: Rus6PlantIsolation skipped: needs the blocks and rus6 plugins")
endif()
