# models/core: the shared mathematics (rotations, profiles, rigid bodies, kinematic trees,
# Newton–Euler, the IDA wrapper). One concept per source file.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mechsim_core STATIC ${core_sources})
add_library(mechsim::core ALIAS mechsim_core)
target_include_directories(mechsim_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mechsim_core
  PUBLIC mechsim::interfaces Eigen3::Eigen
  PRIVATE SUNDIALS::ida_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::nvecserial_shared mechsim_warnings)
# Linked statically into plugins: keep core symbols out of every plugin's exports.
set_target_properties(mechsim_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
