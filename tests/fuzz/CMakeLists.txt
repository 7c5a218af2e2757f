# Fuzz targets of the two readers of untrusted text (README.md here). Every build makes a replay
# program of each, which the tests run over the seeds and the kept regression cases; a build with
# MECHSIM_FUZZ (clang) also makes the libFuzzer programs that scripts/fuzz.sh runs.
set(mechsim_fuzz_targets scenario model_description)
set(scenario_fuzz_link mechsim::host)
set(model_description_fuzz_link mechsim_fmi_import)
set(scenario_fuzz_inputs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/scenario ${CMAKE_CURRENT_SOURCE_DIR}/regressions/scenario
                         ${CMAKE_SOURCE_DIR}/scenarios)
set(model_description_fuzz_inputs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/model_description
                                  ${CMAKE_CURRENT_SOURCE_DIR}/regressions/model_description
                                  ${CMAKE_SOURCE_DIR}/tests/fmi/lag_gain)

foreach(target ${mechsim_fuzz_targets})
  add_executable(${target}_fuzz_replay ${target}_fuzz.cpp replay_main.cpp)
  target_link_libraries(${target}_fuzz_replay PRIVATE ${${target}_fuzz_link} mechsim_warnings)
  add_test(NAME Fuzz.${target}_seeds_and_regressions
           COMMAND ${target}_fuzz_replay ${${target}_fuzz_inputs})
  if(MECHSIM_FUZZ)
    add_executable(${target}_fuzzer ${target}_fuzz.cpp)
    target_link_libraries(${target}_fuzzer PRIVATE ${${target}_fuzz_link} mechsim_warnings)
    target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
