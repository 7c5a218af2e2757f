# models/rus6: the 6-RUS parallel robot of the RUS thesis (docs/mechanisms/rus6.md): parameters,
# closed-form inverse kinematics, inverse dynamics (78×78 thesis system and the reduced production
# path) and the forward-dynamics DAE. One concept per source file.
file(GLOB rus6_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mechsim_rus6_model STATIC ${rus6_sources})
add_library(mechsim::rus6_model ALIAS mechsim_rus6_model)
target_include_directories(mechsim_rus6_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mechsim_rus6_model PUBLIC mechsim::core Eigen3::Eigen PRIVATE mechsim_warnings)
