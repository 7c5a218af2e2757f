# rus6 benchmarks (not run by ctest): IK per call, inverse dynamics per call (78x78 and production),
# and the real-time factor of scenarios/rus6_tracking.yaml (10 s at a 1 ms step) through the host.
find_package(benchmark REQUIRED)
add_executable(rus6_bench rus6_bench.cpp)
target_link_libraries(rus6_bench PRIVATE mechsim::rus6_model benchmark::benchmark_main mechsim_warnings)
if(TARGET mechsim::host AND TARGET mechsim_plugin_blocks AND TARGET mechsim_plugin_rus6)
  target_link_libraries(rus6_bench PRIVATE mechsim::host)
  add_dependencies(rus6_bench mechsim_plugin_blocks mechsim_plugin_rus6)
  target_compile_definitions(rus6_bench PRIVATE RUS6_TRACKING_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/rus6_tracking.yaml")
endif()
