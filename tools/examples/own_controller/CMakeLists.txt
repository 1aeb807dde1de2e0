# A controller of your own, run by castor's run pipeline: the whole build file.
cmake_minimum_required(VERSION 3.22)
project(own_controller CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(castor REQUIRED)
add_executable(own_controller own_controller.cpp)
target_link_libraries(own_controller PRIVATE castor::app)
