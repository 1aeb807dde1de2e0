# The Python module `castor` (pybind11): the native core castor._castor beside the pure-Python
# package in python/castor/. The build tree's build/<preset>/python is an importable package
# folder (PYTHONPATH=build/default/python); `cmake --install` puts the package into
# CASTOR_PYTHON_INSTALL_DIR.
#
# Debian's interpreter, explicitly: a python3 found first on PATH (pyenv, a virtualenv) may be
# another version with no numpy, and an extension built for one CPython does not load in another.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the castor module is built for (Debian's)")
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(CASTOR_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(castor_python MODULE src/castor_module.cpp)
target_link_libraries(castor_python PRIVATE castor::app)
if(TARGET castor_render_module)
  add_dependencies(castor_python castor_render_module castor_live_module)  # loaded by castor.run(video=True), Renderer, view
endif()
target_compile_options(castor_python PRIVATE ${CASTOR_WARNINGS})
set_target_properties(castor_python PROPERTIES
  OUTPUT_NAME _castor
  LIBRARY_OUTPUT_DIRECTORY ${CASTOR_PYTHON_DIR}/castor)

# The pure-Python part, copied next to the extension at build time.
set(CASTOR_PYTHON_SOURCES castor/__init__.py castor/env.py)
foreach(f ${CASTOR_PYTHON_SOURCES})
  add_custom_command(OUTPUT ${CASTOR_PYTHON_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CASTOR_PYTHON_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND CASTOR_PYTHON_COPIES ${CASTOR_PYTHON_DIR}/${f})
endforeach()
add_custom_target(castor_python_package ALL DEPENDS ${CASTOR_PYTHON_COPIES})
add_dependencies(castor_python castor_python_package)

set(CASTOR_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where `cmake --install` puts the castor package, relative to the prefix (Debian: on sys.path for /usr/local and /usr)")
install(TARGETS castor_python LIBRARY DESTINATION ${CASTOR_PYTHON_INSTALL_DIR}/castor COMPONENT python)
install(FILES ${CASTOR_PYTHON_SOURCES} DESTINATION ${CASTOR_PYTHON_INSTALL_DIR}/castor COMPONENT python)

if(CASTOR_BUILD_TESTS)
  # pytest with Debian's interpreter on the build tree's package, one CTest test per file (so
  # `ctest -j` spreads them); scene paths are relative to the source tree.
  file(GLOB CASTOR_PYTHON_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${CASTOR_PYTHON_TEST_FILES})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(python_${test_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CASTOR_PYTHON_DIR};CASTOR_EXE=$<TARGET_FILE:castor>;CASTOR_SOURCE_DIR=${CMAKE_SOURCE_DIR};CASTOR_BUILD_DIR=${CMAKE_BINARY_DIR};CASTOR_PYTHON_INSTALL_DIR=${CASTOR_PYTHON_INSTALL_DIR}"
      TIMEOUT 600)
  endforeach()
endif()
