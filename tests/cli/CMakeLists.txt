castor_add_test(castor_cli_tests SOURCES test_cli.cpp LIBS castor::core)
add_dependencies(castor_cli_tests castor)

# The library is installable and exports a CMake package: install this build to a scratch
# prefix, then build and run the own_world example against it with find_package(castor).
add_test(NAME InstallAndFindPackage
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(InstallAndFindPackage PROPERTIES LABELS install TIMEOUT 600)
# The installed headers are the API (plugin/public_headers.cmake): at most 25, README.md's list,
# each compiling on its own against the installed tree alone.
add_test(NAME InstalledHeadersAreTheApi
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DMAX_HEADERS=25
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_headers_test -P ${CMAKE_CURRENT_SOURCE_DIR}/install_headers_test.cmake)
set_tests_properties(InstalledHeadersAreTheApi PROPERTIES LABELS install TIMEOUT 600)
if(TARGET castor_render)
  target_compile_definitions(castor_cli_tests PRIVATE CASTOR_TEST_RENDER=1)
endif()
