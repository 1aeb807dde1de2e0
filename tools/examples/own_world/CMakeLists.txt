# A program of your own that uses castor's plugin: the whole build file.
cmake_minimum_required(VERSION 3.22)
project(own_world CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(castor REQUIRED)
add_executable(own_world own_world.cpp)
target_link_libraries(own_world PRIVATE castor::bullet)
