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
