# The layers point one way: every #include "castor/<area>/..." of plugin/ follows plugin/layers.cmake.
add_test(NAME LayersPointOneWay
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DLAYERS=${PROJECT_SOURCE_DIR}/plugin/layers.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
# The check names an include that runs up, in either include form, and a folder the table lacks.
add_test(NAME LayersRejectUpwardInclude
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture -DLAYERS=${PROJECT_SOURCE_DIR}/plugin/layers.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(LayersRejectUpwardInclude PROPERTIES
  PASS_REGULAR_EXPRESSION "plugin/src/gui: area gui is not in CASTOR_AREAS[^\n]*\n[^\n]*plugin/src/hydro/leak.cpp: hydro includes app .#include \"castor/app/run.hpp\"., but hydro may include only: core gait[^\n]*\n[^\n]*plugin/include/castor/render/leak.hpp: render includes app .#include <castor/app/render_run.hpp>., but render may include only: core io mesh robot")
# ... and a table that points both ways, or names an area it does not list.
add_test(NAME LayersRejectCyclicTable
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture -DLAYERS=${CMAKE_CURRENT_SOURCE_DIR}/fixture/cyclic_layers.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(LayersRejectCyclicTable PROPERTIES
  PASS_REGULAR_EXPRESSION "cyclic_layers.cmake: core uses io, which is listed after it in CASTOR_AREAS[^\n]*\n[^\n]*cyclic_layers.cmake: hydro uses app, which is not in CASTOR_AREAS")
