find_package(benchmark REQUIRED)
add_executable(bench_core_tree bench_core_tree.cpp)
target_include_directories(bench_core_tree PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/core_tree)
target_link_libraries(bench_core_tree PRIVATE mechsim::core benchmark::benchmark mechsim_warnings)

# Humanoid: inverse dynamics (NOC, RNEA) and leg IK per call, real-time factor of the walk scenario.
add_executable(bench_humanoid bench_humanoid.cpp)
target_include_directories(bench_humanoid PRIVATE ${PROJECT_SOURCE_DIR}/tests/validation/humanoid)
target_compile_definitions(bench_humanoid PRIVATE MECHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           MECHSIM_BUILD_PLUGIN_DIR="${MECHSIM_PLUGIN_DIR}")
target_link_libraries(bench_humanoid PRIVATE mechsim::humanoid_model mechsim::host benchmark::benchmark mechsim_warnings)
add_dependencies(bench_humanoid mechsim_plugin_humanoid)
if(TARGET mechsim_plugin_blocks)
  add_dependencies(bench_humanoid mechsim_plugin_blocks)
endif()
