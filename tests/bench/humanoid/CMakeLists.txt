find_package(benchmark REQUIRED)
add_executable(bench_core_tree bench_core_tree.cpp)
target_include_directories(bench_core_tree PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/core_tree)
target_link_libraries(bench_core_tree PRIVATE mechsim::core benchmark::benchmark mechsim_warnings)

# Humanoid: inverse dynamics (NOC, RNEA) and leg IK per call.
add_executable(bench_humanoid bench_humanoid.cpp)
target_include_directories(bench_humanoid PRIVATE ${PROJECT_SOURCE_DIR}/tests/validation/humanoid)
target_link_libraries(bench_humanoid PRIVATE mechsim::humanoid_model benchmark::benchmark mechsim_warnings)
