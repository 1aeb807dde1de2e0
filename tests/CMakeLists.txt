# GoogleTest suites under CTest. Each test file mirrors one source file (named in its first line).
find_package(GTest REQUIRED)
include(GoogleTest)

# The tests' main (scratch_main.cpp): a scratch folder per test process, removed at its end.
add_library(castor_test_main STATIC scratch_main.cpp)
target_link_libraries(castor_test_main PUBLIC GTest::gtest)

# castor_add_test(name SOURCES ... LIBS ...): one executable per area, tests discovered by CTest.
function(castor_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest castor_test_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    CASTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CASTOR_BINARY="$<TARGET_FILE:castor>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

# One folder per area of plugin/src, its tests named after the units they test
# (tests/<area>/test_<unit>.cpp), each folder one executable calling castor_add_test.
foreach(area core gait io mesh sensors hydro control robot analysis dynamics render scene reference theory
             validation app)
  add_subdirectory(${area})
endforeach()
# Folders that test whole programs, not one area: the command line and the installed package,
# bad input and how runs end through the real binary, and (below) the docs, the layers, sweeps.
add_subdirectory(cli)
add_subdirectory(reliability)
add_subdirectory(docs)  # citations of docs/ resolve
add_subdirectory(layers)  # includes follow plugin/layers.cmake
add_subdirectory(sweep)  # castor sweep, and the Slurm and Dask engines (label cluster)
add_subdirectory(cfd)  # castor cfd, with OpenFOAM
