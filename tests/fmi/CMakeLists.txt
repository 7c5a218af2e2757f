# FMI export tests: the plain-C importer (fmi_driver.c, compiled as C, no mechsim header) runs exported
# FMUs; the gtest suites check the archive, modelDescription.xml, the binary and the error messages.
enable_language(C)
add_executable(fmi_driver fmi_driver.c)
set_target_properties(fmi_driver PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS ON)
target_compile_options(fmi_driver PRIVATE -Wall -Wextra $<$<BOOL:${MECHSIM_WERROR}>:-Werror>)
target_link_libraries(fmi_driver PRIVATE ${CMAKE_DL_LIBS})

mechsim_add_gtest(NAME fmi_tests SOURCES fmi_driver_test.cpp fmi_export_test.cpp state_machine_test.cpp
  ${PROJECT_SOURCE_DIR}/fmi/wrapper/state_machine.cpp
  LINK mechsim_fmi_export PkgConfig::LIBZIP tinyxml2::tinyxml2)
target_include_directories(fmi_tests PRIVATE ${PROJECT_SOURCE_DIR}/fmi/wrapper)
# Every in-tree kind is exported: the tests need every plugin of the build.
add_dependencies(fmi_tests mechsim fmi_driver mechsim_fmu3 mechsim_fmu2 mechsim_plugin_conformance_fixture_correct)
foreach(plugin blocks rus6 rrrur3 humanoid)
  if(TARGET mechsim_plugin_${plugin})
    add_dependencies(fmi_tests mechsim_plugin_${plugin})
  endif()
endforeach()
target_compile_definitions(fmi_tests PRIVATE
  MECHSIM_BINARY="$<TARGET_FILE:mechsim>"
  MECHSIM_FMI_DRIVER="$<TARGET_FILE:fmi_driver>"
  MECHSIM_FMU_BINARY_DIR="${MECHSIM_FMU_BINARY_DIR}"
  MECHSIM_SLIDER_CRANK_PLUGIN="$<TARGET_FILE:mechsim_plugin_conformance_fixture_correct>")

# An independent exporter: the hand-written FMU of lag_gain/ (plain C, no mechsim or FMI header),
# FMI 3.0 and 2.0, zipped by CMake into build/tests/fmi/lag_gain3.fmu and lag_gain2.fmu. With a
# FAULT (lag_gain_faults.h), a variant with that one defect for the conformance kit's tests:
# build/tests/fmi/faulty/lag_gain3_<fault>.fmu.
function(lag_gain_fmu version fault)
  if(version EQUAL 3)
    set(platform x86_64-linux)
  else()
    set(platform linux64)
  endif()
  if(fault)
    string(TOLOWER ${fault} name)
    set(name lag_gain${version}_${name})
    set(fmu ${CMAKE_CURRENT_BINARY_DIR}/faulty/${name}.fmu)
  else()
    set(name lag_gain${version})
    set(fmu ${CMAKE_CURRENT_BINARY_DIR}/${name}.fmu)
  endif()
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/stage/${name})
  add_library(${name}_binary MODULE lag_gain/lag_gain_fmi${version}.c lag_gain/lag_gain_unsupported${version}.c)
  set_target_properties(${name}_binary PROPERTIES PREFIX "" OUTPUT_NAME lag_gain
    C_STANDARD 99 C_STANDARD_REQUIRED ON C_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/${platform})
  target_compile_options(${name}_binary PRIVATE -Wall -Wextra $<$<BOOL:${MECHSIM_WERROR}>:-Werror>)
  set_source_files_properties(lag_gain/lag_gain_unsupported${version}.c PROPERTIES COMPILE_OPTIONS -Wno-unused-parameter)
  if(fault)
    target_compile_definitions(${name}_binary PRIVATE LAG_GAIN_FAULT=LAG_GAIN_FAULT_${fault})
  endif()
  target_link_libraries(${name}_binary PRIVATE m)
  add_custom_command(OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/lag_gain/modelDescription${version}.xml
            ${stage}/modelDescription.xml
    COMMAND ${CMAKE_COMMAND} -E rm -f ${fmu}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/faulty
    COMMAND ${CMAKE_COMMAND} -E tar cf ${fmu} --format=zip modelDescription.xml binaries
    WORKING_DIRECTORY ${stage}
    DEPENDS ${name}_binary ${CMAKE_CURRENT_SOURCE_DIR}/lag_gain/modelDescription${version}.xml
    COMMENT "Zipping the hand-written FMU ${name}.fmu")
  add_custom_target(${name}_fmu DEPENDS ${fmu})
endfunction()
lag_gain_fmu(3 "")
lag_gain_fmu(2 "")
set(LAG_GAIN_FAULTS MISSING_FUNCTION ANY_TOKEN TERMINATE_ANYTIME ACCEPT_NAN LOSSY_STATE FIXED_STEP FIXED_INTERNAL_STEP
  STATEFUL_GET LATE_UNSAVED_STATE)
foreach(fault ${LAG_GAIN_FAULTS})
  lag_gain_fmu(3 ${fault})
endforeach()

# FMU import: the hand-written FMUs in scenarios with mechsim plugins, broken FMUs, `describe`; and the
# round trip (every kind of three shipped scenarios exported and imported again, CSV bit-identical).
# MECHSIM_REFERENCE_FMUS (optional) is a folder of third-party Reference FMUs with expected results.
set(MECHSIM_REFERENCE_FMUS "" CACHE PATH
    "Folder with the Modelica Reference FMUs (fmi2/, fmi3/, expected/); the import test skips them if empty")
# fmi_typed_test exports the host test fixture fixture.typed (tests/host/fixtures).
mechsim_add_gtest(NAME fmi_import_tests SOURCES fmi_import_test.cpp fmi_broken_fmu_test.cpp fmi_round_trip_test.cpp
  fmi_reference_fmus_test.cpp fmi_typed_test.cpp
  LINK mechsim::host PkgConfig::LIBZIP)
add_dependencies(fmi_import_tests mechsim lag_gain3_fmu lag_gain2_fmu mechsim_fmu3 mechsim_fmu2
  mechsim_plugin_host_fixture)
foreach(plugin blocks rus6 rrrur3 humanoid)
  if(TARGET mechsim_plugin_${plugin})
    add_dependencies(fmi_import_tests mechsim_plugin_${plugin})
  endif()
endforeach()
target_compile_definitions(fmi_import_tests PRIVATE
  MECHSIM_BINARY="$<TARGET_FILE:mechsim>"
  MECHSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  MECHSIM_LAG_GAIN_FMU3="${CMAKE_CURRENT_BINARY_DIR}/lag_gain3.fmu"
  MECHSIM_LAG_GAIN_FMU2="${CMAKE_CURRENT_BINARY_DIR}/lag_gain2.fmu"
  MECHSIM_REFERENCE_FMUS="${MECHSIM_REFERENCE_FMUS}"
  MECHSIM_HOST_FIXTURE_DIR="${MECHSIM_HOST_FIXTURE_DIR}")

# The conformance kit's FMU checks (conformance/, fmu_runner.hpp): the good FMUs (both
# hand-written ones, exported ones) pass every check; each broken FMU, a faulty variant of lag_gain/
# or one edited in the test, fails exactly the check meant for its defect.
mechsim_add_gtest(NAME fmi_conformance_tests SOURCES fmi_conformance_test.cpp
  LINK mechsim::conformance_fmu mechsim::host mechsim_fmi_common PkgConfig::LIBZIP)
add_dependencies(fmi_conformance_tests mechsim mechsim_conformance_runner lag_gain3_fmu lag_gain2_fmu mechsim_fmu3
  mechsim_fmu2)
foreach(fault ${LAG_GAIN_FAULTS})
  string(TOLOWER ${fault} name)
  add_dependencies(fmi_conformance_tests lag_gain3_${name}_fmu)
endforeach()
foreach(plugin blocks rus6)
  if(TARGET mechsim_plugin_${plugin})
    add_dependencies(fmi_conformance_tests mechsim_plugin_${plugin})
  endif()
endforeach()
target_compile_definitions(fmi_conformance_tests PRIVATE
  MECHSIM_BINARY="$<TARGET_FILE:mechsim>"
  MECHSIM_CONFORMANCE_RUNNER="$<TARGET_FILE:mechsim_conformance_runner>"
  MECHSIM_LAG_GAIN_FMU3="${CMAKE_CURRENT_BINARY_DIR}/lag_gain3.fmu"
  MECHSIM_LAG_GAIN_FMU2="${CMAKE_CURRENT_BINARY_DIR}/lag_gain2.fmu"
  MECHSIM_FAULTY_FMU_DIR="${CMAKE_CURRENT_BINARY_DIR}/faulty")
