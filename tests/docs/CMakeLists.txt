# The references from code, tests and documents into docs/ (reference_check.hpp): a checker
# program run on the whole repository, and its own tests on the fixture tree. This folder is
# excluded from the repository run, because its sources and fixtures hold broken references on
# purpose.
add_library(mechsim_reference_check STATIC reference_check.cpp)
target_link_libraries(mechsim_reference_check PRIVATE mechsim_warnings)
# GCC 12 reports std::function members inside libstdc++'s <regex> as maybe uninitialised when built
# with the sanitizers (a false positive in the library header, not in this code).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(mechsim_reference_check PRIVATE -Wno-maybe-uninitialized)
endif()

add_executable(mechsim_check_references check_references_main.cpp)
target_link_libraries(mechsim_check_references PRIVATE mechsim_reference_check mechsim_warnings)
add_test(NAME DocReferences.Repository
         COMMAND mechsim_check_references ${PROJECT_SOURCE_DIR} --exclude tests/docs)
# The program's exit status on the fixture tree, which holds broken references: it must fail.
add_test(NAME DocReferences.ProgramFailsOnTheBrokenFixture
         COMMAND mechsim_check_references ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set_tests_properties(DocReferences.ProgramFailsOnTheBrokenFixture PROPERTIES WILL_FAIL TRUE)

mechsim_add_gtest(NAME docs_tests SOURCES reference_check_test.cpp LINK mechsim_reference_check)
target_compile_definitions(docs_tests PRIVATE MECHSIM_DOCS_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
