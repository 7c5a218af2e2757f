# models/humanoid: the 28-DOF biped of the humanoid thesis (parameters, tree, leg IK, NOC and
# physical-mode inverse dynamics, gait generator, forward DAE). One concept per source file.
file(GLOB humanoid_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mechsim_humanoid_model STATIC ${humanoid_sources})
add_library(mechsim::humanoid_model ALIAS mechsim_humanoid_model)
target_include_directories(mechsim_humanoid_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mechsim_humanoid_model PUBLIC mechsim::core PRIVATE yaml-cpp mechsim_warnings)
