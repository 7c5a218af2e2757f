# Helpers shared by the test suites (finite differences, tolerances).
add_library(mechsim_test_support INTERFACE)
target_include_directories(mechsim_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mechsim_test_support INTERFACE Eigen3::Eigen)
# 1 in the sanitizer builds, where long simulations run a shortened horizon (horizon.hpp).
target_compile_definitions(mechsim_test_support
                           INTERFACE MECHSIM_TEST_SANITIZED=$<OR:$<BOOL:${MECHSIM_SANITIZE}>,$<BOOL:${MECHSIM_TSAN}>>)
