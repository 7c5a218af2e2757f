cmake_minimum_required(VERSION 3.22)
project(mechsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # models are linked into plugin shared libraries
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MECHSIM_WERROR "Treat warnings in project code as errors" OFF)
option(MECHSIM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MECHSIM_TSAN "Build with ThreadSanitizer (for the host's multi-threaded tests)" OFF)
option(MECHSIM_FUZZ "Build the libFuzzer programs of tests/fuzz (clang; with MECHSIM_SANITIZE)" OFF)
option(MECHSIM_BUILD_TESTS "Build the test suites" ON)
option(MECHSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
set(MECHSIM_ANCHORS_PREFIX "" CACHE PATH
    "Install prefix holding RBDL and Pinocchio (built outside this repository); builds core_anchors_bench")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# FMU archives. Through pkg-config: Debian 12's libzip CMake package names tools (zipcmp, ...) that
# libzip-dev does not install, so find_package(libzip) fails.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
# Sweep results (libhdf5-dev): the serial library by name, since hdf5.pc may point at an MPI build.
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)
find_package(tinyxml2 REQUIRED)  # modelDescription.xml

# Warnings for project targets only (dependencies are found as SYSTEM includes).
add_library(mechsim_warnings INTERFACE)
target_compile_options(mechsim_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${MECHSIM_WERROR}>:-Werror>)
if(MECHSIM_SANITIZE AND MECHSIM_TSAN)
  message(FATAL_ERROR "MECHSIM_SANITIZE and MECHSIM_TSAN exclude each other: AddressSanitizer and "
                      "ThreadSanitizer cannot instrument the same program")
endif()
if(MECHSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MECHSIM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(MECHSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MECHSIM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for libFuzzer in every library the fuzz targets link; the targets add the
  # libFuzzer driver itself (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Plugins land in one folder so the host finds them without configuration.
set(MECHSIM_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The generic FMU binaries that `mechsim export-fmu` copies into every FMU.
set(MECHSIM_FMU_BINARY_DIR ${CMAKE_BINARY_DIR}/fmi)

include(cmake/MechsimPlugin.cmake)

add_subdirectory(interfaces)
add_subdirectory(models)
add_subdirectory(plugins)
add_subdirectory(host)
add_subdirectory(fmi)
add_subdirectory(conformance)
# The command-line program with every in-tree plugin and the FMU binaries, no tests or benchmarks.
add_custom_target(mechsim_runtime DEPENDS mechsim mechsim_plugin_rus6 mechsim_plugin_rrrur3
                                          mechsim_plugin_humanoid mechsim_plugin_blocks mechsim_fmu3 mechsim_fmu2)
# What scripts/demo.sh builds: only what its scenario (rus6_tracking.yaml) loads.
add_custom_target(mechsim_demo DEPENDS mechsim mechsim_plugin_rus6 mechsim_plugin_blocks)
if(MECHSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation and the find_package(mechsim) package for out-of-tree plugins.
include(cmake/MechsimPackage.cmake)
