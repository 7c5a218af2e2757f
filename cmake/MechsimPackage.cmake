# Installation and the CMake package. After `cmake --install`, an external project writes
#   find_package(mechsim REQUIRED)
#   mechsim_add_plugin(NAME my_robot SOURCES ... LINK mechsim::core)
# and gets mechsim::interfaces, mechsim::core, mechsim::plugin_sdk, mechsim::host_plugins,
# mechsim::conformance (the conformance kit, conformance/) and the mechsim-conformance program.
# Included at the end of the top-level CMakeLists.txt, when every target exists.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(MECHSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mechsim)

set(package_targets mechsim_warnings mechsim_interfaces mechsim_core mechsim_plugin_sdk mechsim_host_plugins
                    mechsim_conformance mechsim_conformance_runner)
# The exported names drop the "mechsim_" prefix: mechsim::core, not mechsim::mechsim_core.
set_target_properties(mechsim_warnings PROPERTIES EXPORT_NAME warnings)
set_target_properties(mechsim_interfaces PROPERTIES EXPORT_NAME interfaces)
set_target_properties(mechsim_core PROPERTIES EXPORT_NAME core)
set_target_properties(mechsim_plugin_sdk PROPERTIES EXPORT_NAME plugin_sdk)
set_target_properties(mechsim_host_plugins PROPERTIES EXPORT_NAME host_plugins)
set_target_properties(mechsim_conformance_runner PROPERTIES EXPORT_NAME conformance_runner)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/interfaces/mechsim ${PROJECT_SOURCE_DIR}/models/core/include/mechsim
                  ${PROJECT_SOURCE_DIR}/plugins/sdk/include/mechsim ${PROJECT_SOURCE_DIR}/conformance/include/mechsim
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_SOURCE_DIR}/host/include/mechsim/host/plugin_loader.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mechsim/host)
install(TARGETS ${package_targets} EXPORT mechsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mechsimTargets NAMESPACE mechsim:: DESTINATION ${MECHSIM_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mechsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mechsimConfig.cmake INSTALL_DESTINATION ${MECHSIM_INSTALL_CMAKEDIR})
# 0.x: a new minor version may change the ABI (kAbiMajor), so only the same minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mechsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mechsimConfig.cmake ${PROJECT_BINARY_DIR}/mechsimConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/MechsimPlugin.cmake
        DESTINATION ${MECHSIM_INSTALL_CMAKEDIR})
