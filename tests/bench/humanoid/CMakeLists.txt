find_package(benchmark REQUIRED)
add_executable(core_tree_bench core_tree_bench.cpp)
target_include_directories(core_tree_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/core_tree)
target_link_libraries(core_tree_bench PRIVATE mechsim::core benchmark::benchmark mechsim_warnings)

# The same chain in RBDL and Pinocchio side by side (optional): MECHSIM_ANCHORS_PREFIX names an
# install prefix with RBDL (lib/librbdl, include/rbdl) and Pinocchio (its CMake package; header-only
# algorithms suffice). Both come from outside this repository; they get the same compiler and
# CMAKE_BUILD_TYPE flags as mechsim (RBDL's library when it was built, Pinocchio's templates here).
if(MECHSIM_ANCHORS_PREFIX)
  find_path(MECHSIM_RBDL_INCLUDE_DIR rbdl/rbdl.h PATHS ${MECHSIM_ANCHORS_PREFIX}/include NO_DEFAULT_PATH)
  find_library(MECHSIM_RBDL_LIBRARY rbdl PATHS ${MECHSIM_ANCHORS_PREFIX}/lib NO_DEFAULT_PATH)
  find_package(pinocchio CONFIG QUIET PATHS ${MECHSIM_ANCHORS_PREFIX} NO_DEFAULT_PATH)
  if(MECHSIM_RBDL_INCLUDE_DIR AND MECHSIM_RBDL_LIBRARY AND pinocchio_FOUND)
    add_executable(core_anchors_bench core_anchors_bench.cpp)
    target_include_directories(core_anchors_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/core_tree)
    target_include_directories(core_anchors_bench SYSTEM PRIVATE ${MECHSIM_RBDL_INCLUDE_DIR})
    target_link_libraries(core_anchors_bench PRIVATE mechsim::core ${MECHSIM_RBDL_LIBRARY} pinocchio::pinocchio
                          benchmark::benchmark mechsim_warnings)
    set_target_properties(core_anchors_bench PROPERTIES BUILD_RPATH ${MECHSIM_ANCHORS_PREFIX}/lib)
    message(STATUS "core_anchors_bench: RBDL ${MECHSIM_RBDL_LIBRARY}, Pinocchio ${pinocchio_VERSION}")
  else()
    message(WARNING "core_anchors_bench skipped: MECHSIM_ANCHORS_PREFIX=${MECHSIM_ANCHORS_PREFIX} lacks "
                    "RBDL (include ${MECHSIM_RBDL_INCLUDE_DIR}, library ${MECHSIM_RBDL_LIBRARY}) or Pinocchio "
                    "(found: ${pinocchio_FOUND})")
  endif()
else()
  message(STATUS "core_anchors_bench skipped (RBDL and Pinocchio side by side): set MECHSIM_ANCHORS_PREFIX")
endif()

# Humanoid: inverse dynamics (NOC, RNEA) and leg IK per call.
add_executable(humanoid_bench humanoid_bench.cpp)
target_include_directories(humanoid_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/validation/humanoid)
target_link_libraries(humanoid_bench PRIVATE mechsim::humanoid_model benchmark::benchmark mechsim_warnings)
