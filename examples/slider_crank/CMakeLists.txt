# The slider-crank example plugin, built out of tree against an installed mechsim:
#   cmake -S examples/slider_crank -B build-example -DCMAKE_PREFIX_PATH=<mechsim prefix>
#   cmake --build build-example && ctest --test-dir build-example
cmake_minimum_required(VERSION 3.22)
project(slider_crank_plugin VERSION 1.0.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(mechsim 0.1 REQUIRED)

# lib/mechsim_slider_crank.so in <build>/plugins, hidden symbols except the entry point.
mechsim_add_plugin(NAME slider_crank
  SOURCES src/parameters.cpp src/kinematics.cpp src/dynamics.cpp src/mechanism.cpp
          src/visuals.cpp src/plant.cpp src/ik_component.cpp src/inverse_dynamics_component.cpp src/plugin.cpp src/export.cpp
  LINK mechsim::core)

# The conformance kit, linked as a library, checks the plugin as a test of this project.
add_executable(slider_crank_conformance conformance_main.cpp)
target_link_libraries(slider_crank_conformance PRIVATE mechsim::conformance)
enable_testing()
add_test(NAME conformance COMMAND slider_crank_conformance $<TARGET_FILE:mechsim_plugin_slider_crank>
                                  --junit ${CMAKE_BINARY_DIR}/conformance.xml)
