add_executable(castor castor_main.cpp)
target_link_libraries(castor PRIVATE castor::app CLI11::CLI11)
target_compile_options(castor PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS castor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
