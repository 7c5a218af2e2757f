# cmake -P script for the conformance.sdk_external_plugin test (see CMakeLists.txt next to it).
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${what}:\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc})")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
step("install mechsim into ${prefix}" ${CMAKE_COMMAND} --install ${MECHSIM_BUILD_DIR} --prefix ${prefix})
step("configure the example against it" ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${build}
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} "-DCMAKE_CXX_FLAGS=${EXTRA_FLAGS}"
     "-DCMAKE_EXE_LINKER_FLAGS=${EXTRA_FLAGS}" "-DCMAKE_MODULE_LINKER_FLAGS=${EXTRA_FLAGS}")
step("build the example" ${CMAKE_COMMAND} --build ${build} -j2)
step("conformance kit on the example" ${CMAKE_CTEST_COMMAND} --test-dir ${build} --output-on-failure)
file(READ ${build}/conformance.xml junit)
if(NOT junit MATCHES "failures=\"0\"" OR junit MATCHES "<failure")
  message(FATAL_ERROR "the JUnit report lists failures:\n${junit}")
endif()

if(MECHSIM_EXE)
  step("mechsim run the example scenario" ${MECHSIM_EXE} run ${EXAMPLE_DIR}/scenario.yaml
       -o ${WORK_DIR}/hold.csv --plugin-path ${build}/plugins)
  file(STRINGS ${WORK_DIR}/hold.csv rows)
  list(LENGTH rows n)
  if(NOT n EQUAL 102)  # header + t = 0, 0.01, ..., 1
    message(FATAL_ERROR "expected 102 lines in hold.csv, got ${n}")
  endif()
else()
  message(STATUS "no mechsim program in this build: scenario run skipped")
endif()
