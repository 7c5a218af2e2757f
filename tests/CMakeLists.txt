find_package(GTest REQUIRED)
include(GoogleTest)

# Adds every direct subfolder of the current folder that has a CMakeLists.txt, so each suite and
# each mechanism's tests live in their own folder.
function(mechsim_add_test_subdirectories)
  file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(child ${children})
    if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()

# mechsim_add_gtest(NAME <name> SOURCES <src>... [LINK <targets>...])
function(mechsim_add_gtest)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LINK" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE GTest::gtest_main mechsim_test_support mechsim_warnings ${ARG_LINK})
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "MECHSIM_PLUGIN_DIR=${MECHSIM_PLUGIN_DIR}")
endfunction()

add_subdirectory(support)
foreach(suite unit validation conformance host fmi docs fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
if(MECHSIM_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
