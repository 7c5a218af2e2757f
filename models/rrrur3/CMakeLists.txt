# models/rrrur3: the 3-RRRUR surgical parallel mechanism (docs/mechanisms/rrrur3.md): parameters,
# closed-form IK, statics (78×78), inverse dynamics, and the forward-dynamics DAE.
file(GLOB rrrur3_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mechsim_rrrur3_model STATIC ${rrrur3_sources})
add_library(mechsim::rrrur3_model ALIAS mechsim_rrrur3_model)
target_include_directories(mechsim_rrrur3_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mechsim_rrrur3_model PUBLIC mechsim::core Eigen3::Eigen PRIVATE mechsim_warnings)
