cmake_minimum_required(VERSION 3.22)
project(castor VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Bullet hydrodynamics plugin and posture-dynamics tools for a beaver-like paddling robot")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CASTOR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CASTOR_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(CASTOR_BUILD_RENDER "Build the OSMesa renderer and video writer" ON)
option(CASTOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(CASTOR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Double precision throughout: the library we link is bullet-float64, and every translation
# unit that includes Bullet sees BT_USE_DOUBLE_PRECISION through the imported target.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64>=3.24)
find_package(urdfdom REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(plugin)
add_subdirectory(tools)

if(CASTOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CASTOR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
