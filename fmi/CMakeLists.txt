# FMI 3.0 / 2.0 Co-Simulation export (fmi/README.md):
#   include/            the FMI C API declarations (fmi3.h, fmi2.h)
#   common/             what export and the FMU binary share: the manifest and the instantiation token
#   wrapper/            the generic FMU binaries libmechsim_fmu3.so / libmechsim_fmu2.so
#   export/             modelDescription.xml, bundling, the zip archive (mechsim_fmi_export, for the CLI)
#   import/             FMUs as host components (mechsim_fmi_import, for the host)

add_library(mechsim_fmi_common STATIC common/src/manifest.cpp common/src/instantiation_token.cpp)
target_include_directories(mechsim_fmi_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                     ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(mechsim_fmi_common PUBLIC mechsim::interfaces PRIVATE mechsim_warnings)
# Linked into the FMU binaries: nothing of it may be exported from them.
set_target_properties(mechsim_fmi_common PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The version-independent part of the FMU binary; the state machine is also unit-tested on its own.
add_library(mechsim_fmu_core OBJECT wrapper/fmu_instance.cpp wrapper/plugin_library.cpp
  wrapper/resource_location.cpp wrapper/state_machine.cpp)
target_include_directories(mechsim_fmu_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/wrapper)
target_link_libraries(mechsim_fmu_core PUBLIC mechsim_fmi_common PRIVATE mechsim_warnings)
set_target_properties(mechsim_fmu_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# One binary per FMI version. It links only the C and C++ runtime (dlopen is in glibc); the component
# plugin and its libraries are loaded from the FMU's resources at instantiation. The version script
# exports the fmiN* functions and nothing else.
foreach(version 3 2)
  add_library(mechsim_fmu${version} SHARED wrapper/fmi${version}_functions.cpp $<TARGET_OBJECTS:mechsim_fmu_core>)
  target_link_libraries(mechsim_fmu${version} PRIVATE mechsim_fmi_common ${CMAKE_DL_LIBS} mechsim_warnings)
  target_include_directories(mechsim_fmu${version} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/wrapper)
  target_link_options(mechsim_fmu${version} PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/wrapper/fmi${version}.map)
  set_target_properties(mechsim_fmu${version} PROPERTIES
    OUTPUT_NAME mechsim_fmu${version}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wrapper/fmi${version}.map
    LIBRARY_OUTPUT_DIRECTORY ${MECHSIM_FMU_BINARY_DIR})
endforeach()

add_library(mechsim_fmi_export STATIC export/src/fmu_export.cpp export/src/model_description.cpp
  export/src/si_units.cpp export/src/plugin_bundle.cpp export/src/fmu_archive.cpp)
target_include_directories(mechsim_fmi_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/export/include)
target_link_libraries(mechsim_fmi_export
  PUBLIC mechsim::host_plugins mechsim_fmi_common
  PRIVATE PkgConfig::LIBZIP tinyxml2::tinyxml2 ${CMAKE_DL_LIBS} mechsim_warnings)
target_compile_definitions(mechsim_fmi_export PRIVATE MECHSIM_VERSION="${PROJECT_VERSION}")

# FMU import (fmi/README.md, "Import"): FMI 3.0 / 2.0 Co-Simulation FMUs as host components. Only the
# FMI declarations are shared with the export; the host links it for `kind: fmu`.
add_library(mechsim_fmi_import STATIC import/src/temporary_folder.cpp import/src/fmu_unzip.cpp
  import/src/fmu_description.cpp import/src/shared_object.cpp import/src/fmu_component.cpp
  import/src/fmu3_component.cpp import/src/fmu2_component.cpp import/src/imported_fmu.cpp)
target_include_directories(mechsim_fmi_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/import/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mechsim_fmi_import PUBLIC mechsim::interfaces
  PRIVATE PkgConfig::LIBZIP tinyxml2::tinyxml2 ${CMAKE_DL_LIBS} mechsim_warnings)
