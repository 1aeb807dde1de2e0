add_executable(castor castor_main.cpp)
target_link_libraries(castor PRIVATE castor::app CLI11::CLI11)
target_link_libraries(castor PRIVATE castor::validation)  # castor validate
target_link_libraries(castor PRIVATE castor::cfd)  # castor cfd
target_compile_options(castor PRIVATE -Wall -Wextra -Wpedantic)
# Every symbol bound at start-up: a sweep forks one process per run, and lazily bound symbols were
# bound again in each (benchmarks/README.md, "Sweeps").
target_link_options(castor PRIVATE -Wl,-z,now)
install(TARGETS castor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
if(TARGET castor_render_module)
  add_dependencies(castor castor_render_module castor_live_module)  # loaded by castor render, run --video, view
endif()

# The example of adding the plugin to your own world, built here against the build tree so it
# cannot rot (tests/cli also builds it against an installed castor through find_package).
add_executable(own_world examples/own_world/own_world.cpp)
target_link_libraries(own_world PRIVATE castor::bullet)

# The example of a controller of your own (control.type = "external"), built here against the
# build tree too; tests/cli builds and runs it against an installed castor.
add_executable(own_controller examples/own_controller/own_controller.cpp)
target_link_libraries(own_controller PRIVATE castor::app)
