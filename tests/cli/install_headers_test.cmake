# The installed headers are the API: installs this build's development component (libraries,
# headers, CMake package) into WORK_DIR/prefix, then checks that at most MAX_HEADERS headers were
# installed, that they are the ones README.md lists under "#### The installed headers", that no
# internal header came with them, and that each compiles on its own, included twice, in a project
# that sees only the installed tree (find_package(castor) from the prefix).
cmake_policy(SET CMP0057 NEW)  # if(... IN_LIST ...)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix --component development
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install --component development failed: ${rc}")
endif()

file(GLOB_RECURSE installed RELATIVE ${WORK_DIR}/prefix/include ${WORK_DIR}/prefix/include/*)
list(SORT installed)
list(LENGTH installed n)
if(n EQUAL 0)
  message(FATAL_ERROR "no header was installed under ${WORK_DIR}/prefix/include")
endif()
if(n GREATER MAX_HEADERS)
  string(REPLACE ";" "\n  " shown "${installed}")
  message(FATAL_ERROR "${n} headers were installed, more than ${MAX_HEADERS} (plugin/public_headers.cmake):\n  ${shown}")
endif()
foreach(internal castor/theory/leg_terms_table.hpp castor/theory/body_frame_dynamics.hpp castor/reference/bullet_robot.hpp
                 castor/hydro/foot_force.hpp castor/app/sweep_runner.hpp castor/render/renderer.hpp)
  if(internal IN_LIST installed)
    message(FATAL_ERROR "an internal header (${internal}) was installed")
  endif()
endforeach()

# README.md's list: the lines "- `castor/...hpp`" of its section "#### The installed headers".
file(READ ${SOURCE_DIR}/README.md readme)
string(FIND "${readme}" "#### The installed headers" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md has no section \"#### The installed headers\"")
endif()
string(SUBSTRING "${readme}" ${at} -1 section)
string(REGEX REPLACE "^#### The installed headers[^\n]*\n" "" section "${section}")
string(REGEX REPLACE "\n#[^\n]*.*$" "" section "${section}")  # up to the next heading
string(REGEX MATCHALL "\n- `(castor/[^`]+)`" items "${section}")
set(listed "")
foreach(item ${items})
  string(REGEX REPLACE "^\n- `([^`]+)`$" "\\1" h "${item}")
  list(APPEND listed ${h})
endforeach()
list(SORT listed)
if(NOT listed STREQUAL installed)
  set(missing ${installed})
  list(REMOVE_ITEM missing ${listed})
  set(extra ${listed})
  list(REMOVE_ITEM extra ${installed})
  message(FATAL_ERROR "README.md's \"The installed headers\" does not list what is installed: installed but not listed: "
                      "${missing}; listed but not installed: ${extra}")
endif()

# Each header alone: one source file per header, compiled against the installed tree only.
set(sources "")
foreach(h ${installed})
  string(MAKE_C_IDENTIFIER "${h}" name)
  file(WRITE ${WORK_DIR}/headers/${name}.cpp "#include \"${h}\"\n#include \"${h}\"  // twice: it guards itself\n")
  list(APPEND sources ${name}.cpp)
endforeach()
string(REPLACE ";" " " sources "${sources}")
file(WRITE ${WORK_DIR}/headers/CMakeLists.txt
  "cmake_minimum_required(VERSION 3.22)\nproject(each_header CXX)\nset(CMAKE_CXX_STANDARD 17)\n"
  "find_package(castor REQUIRED)\n"
  "add_library(each_header OBJECT ${sources})\n"
  "target_compile_options(each_header PRIVATE -Wall -Wextra -Wpedantic)\n"
  "target_link_libraries(each_header PRIVATE castor::bullet castor::app)\n")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/headers -B ${WORK_DIR}/headers/build
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "configuring the header check against the installed castor failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/headers/build -j 2 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "an installed header does not compile on its own against the installed tree "
                      "(a header it includes is not installed: plugin/public_headers.cmake):\n${out}\n${err}")
endif()
message(STATUS "${n} installed headers (at most ${MAX_HEADERS}), each compiles on its own against the installed tree")
