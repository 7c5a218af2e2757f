find_package(benchmark REQUIRED)
add_executable(bench_core_tree bench_core_tree.cpp)
target_include_directories(bench_core_tree PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/core_tree)
target_link_libraries(bench_core_tree PRIVATE mechsim::core benchmark::benchmark mechsim_warnings)

# The same chain in RBDL and Pinocchio side by side (optional): MECHSIM_ANCHORS_PREFIX names an
# install prefix with RBDL (lib/librbdl, include/rbdl) and Pinocchio (its CMake package; header-only
# algorithms suffice). Both come from outside this repository; they get the same compiler and
# CMAKE_BUILD_TYPE flags as mechsim (RBDL's library when it was built, Pinocchio's templates here).
if(MECHSIM_ANCHORS_PREFIX)
  find_path(MECHSIM_RBDL_INCLUDE_DIR rbdl/rbdl.h PATHS ${MECHSIM_ANCHORS_PREFIX}/include NO_DEFAULT_PATH)
  find_library(MECHSIM_RBDL_LIBRARY rbdl PATHS ${MECHSIM_ANCHORS_PREFIX}/lib NO_DEFAULT_PATH)
  find_package(pinocchio CONFIG QUIET PATHS ${MECHSIM_ANCHORS_PREFIX} NO_DEFAULT_PATH)
  if(MECHSIM_RBDL_INCLUDE_DIR AND MECHSIM_RBDL_LIBRARY AND pinocchio_FOUND)
    add_executable(bench_core_anchors bench_core_anchors.cpp)
    target_include_directories(bench_core_anchors PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/core_tree)
    target_include_directories(bench_core_anchors SYSTEM PRIVATE ${MECHSIM_RBDL_INCLUDE_DIR})
    target_link_libraries(bench_core_anchors PRIVATE mechsim::core ${MECHSIM_RBDL_LIBRARY} pinocchio::pinocchio
                          benchmark::benchmark mechsim_warnings)
    set_target_properties(bench_core_anchors PROPERTIES BUILD_RPATH ${MECHSIM_ANCHORS_PREFIX}/lib)
    message(STATUS "bench_core_anchors: RBDL ${MECHSIM_RBDL_LIBRARY}, Pinocchio ${pinocchio_VERSION}")
  else()
    message(WARNING "bench_core_anchors skipped: MECHSIM_ANCHORS_PREFIX=${MECHSIM_ANCHORS_PREFIX} lacks "
                    "RBDL (include ${MECHSIM_RBDL_INCLUDE_DIR}, library ${MECHSIM_RBDL_LIBRARY}) or Pinocchio "
                    "(found: ${pinocchio_FOUND})")
  endif()
else()
  message(STATUS "bench_core_anchors skipped (RBDL and Pinocchio side by side): set MECHSIM_ANCHORS_PREFIX")
endif()

# Humanoid: inverse dynamics (NOC, RNEA) and leg IK per call.
add_executable(bench_humanoid bench_humanoid.cpp)
target_include_directories(bench_humanoid PRIVATE ${PROJECT_SOURCE_DIR}/tests/validation/humanoid)
target_link_libraries(bench_humanoid PRIVATE mechsim::humanoid_model benchmark::benchmark mechsim_warnings)
