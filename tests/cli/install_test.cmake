# Installs castor from BUILD_DIR into WORK_DIR/prefix, builds tools/examples/own_world against it
# with find_package(castor), and runs it (it checks the still robot's rest and the CFD fit's
# terminal speed itself); then the same for tools/examples/own_controller (a turn to 30 deg) and
# for the README's snippet.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()

# Configures and builds the project in source_dir against the installed package only.
function(build_against_install what source_dir build_dir)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${source_dir} -B ${build_dir}
                          -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "configuring ${what} against the installed castor failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${build_dir} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "building ${what} against the installed castor failed:\n${out}\n${err}")
  endif()
endfunction()

build_against_install("the example" ${SOURCE_DIR}/tools/examples/own_world ${WORK_DIR}/build)
execute_process(COMMAND ${WORK_DIR}/build/own_world ${SOURCE_DIR}/scenes/alternate.toml RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(rc)
  message(FATAL_ERROR "the example built against the installed castor failed (${rc})")
endif()

# The controller of one's own (tools/examples/own_controller), against the same installed package:
# it must turn the robot onto the commanded heading (the run is shortened: turn at 4 s of 20).
build_against_install(own_controller ${SOURCE_DIR}/tools/examples/own_controller ${WORK_DIR}/controller_build)
execute_process(COMMAND ${WORK_DIR}/controller_build/own_controller ${SOURCE_DIR}/scenes/alternate.toml
                        --out ${WORK_DIR}/controller_run --turn-deg 30 --turn-at 4
                        --set simulation.duration=20 --set analysis.settle_time=4
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "own_controller: ${out}")
if(rc OR NOT out MATCHES "final heading: ([-+0-9.eE]+) deg")
  message(FATAL_ERROR "own_controller failed (${rc}):\n${out}\n${err}")
endif()
if(CMAKE_MATCH_1 LESS 27 OR CMAKE_MATCH_1 GREATER 33)
  message(FATAL_ERROR "own_controller: the heading after the turn is ${CMAKE_MATCH_1} deg, not within 3 deg of the commanded 30")
endif()
if(NOT EXISTS ${WORK_DIR}/controller_run/summary.json OR NOT EXISTS ${WORK_DIR}/controller_run/theory.csv)
  message(FATAL_ERROR "own_controller left no run folder at ${WORK_DIR}/controller_run")
endif()

# The README's snippet ("The plugin in your own Bullet program"), taken from README.md as it
# stands, built against the same installed package and run: the still robot must stay at rest.
file(READ ${SOURCE_DIR}/README.md readme)
string(FIND "${readme}" "### The plugin in your own Bullet program" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md has no section \"The plugin in your own Bullet program\"")
endif()
string(SUBSTRING "${readme}" ${at} -1 section)
string(FIND "${section}" "```cpp\n" open)
string(FIND "${section}" "\n```\n" close)
if(open EQUAL -1 OR close LESS open)
  message(FATAL_ERROR "README.md's section \"The plugin in your own Bullet program\" has no ```cpp block")
endif()
math(EXPR begin "${open} + 7")
math(EXPR length "${close} + 1 - ${begin}")
string(SUBSTRING "${section}" ${begin} ${length} snippet)
file(WRITE ${WORK_DIR}/snippet/snippet.cpp "${snippet}")
file(WRITE ${WORK_DIR}/snippet/CMakeLists.txt
  "cmake_minimum_required(VERSION 3.22)\nproject(snippet CXX)\nset(CMAKE_CXX_STANDARD 17)\nfind_package(castor REQUIRED)\n"
  "add_executable(snippet snippet.cpp)\ntarget_link_libraries(snippet PRIVATE castor::bullet)\n")
build_against_install("the README's snippet" ${WORK_DIR}/snippet ${WORK_DIR}/snippet/build)
execute_process(COMMAND ${WORK_DIR}/snippet/build/snippet ${SOURCE_DIR}/scenes/alternate.toml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "README snippet: ${out}")
if(rc OR NOT out MATCHES "speed after 5 s: ([-+0-9.eE]+) m/s")
  message(FATAL_ERROR "the README's snippet failed (${rc}):\n${out}\n${err}")
endif()
if(NOT CMAKE_MATCH_1 LESS 0.001)
  message(FATAL_ERROR "the README's snippet: the still robot moves at ${CMAKE_MATCH_1} m/s, more than 1 mm/s")
endif()
