# castor_bench: the Google Benchmark suite. Results and how to read them: README.md.
find_package(benchmark REQUIRED)
# MuJoCo (Debian's libmujoco-dev 2.2.2). Found by header and library rather than its CMake package:
# that package's imported target names /usr/include/libqhull_r/, which libmujoco-dev does not
# depend on, and CMake refuses a target whose include folder is missing.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)

add_executable(castor_bench
  robot_variants.cpp
  bullet_world.cpp
  reference_benchmarks.cpp
  theory_benchmarks.cpp
  scene_benchmarks.cpp
  sweep_run_benchmarks.cpp
)
target_link_libraries(castor_bench PRIVATE castor::bullet castor::app benchmark::benchmark benchmark::benchmark_main)
target_compile_options(castor_bench PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
target_compile_definitions(castor_bench PRIVATE CASTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  message(STATUS "castor_bench: MuJoCo found (${MUJOCO_LIBRARY}), BM_MuJoCoStep is built")
  target_sources(castor_bench PRIVATE mujoco_swimmer.cpp mujoco_benchmarks.cpp)
  target_include_directories(castor_bench SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(castor_bench PRIVATE ${MUJOCO_LIBRARY})
else()
  message(STATUS "castor_bench: MuJoCo not found, BM_MuJoCoStep is left out")
endif()

if(TARGET castor_render)
  target_sources(castor_bench PRIVATE render_benchmarks.cpp)
  target_include_directories(castor_bench PRIVATE ${PROJECT_SOURCE_DIR}/tools)  # keep_freed_heap.hpp
  target_link_libraries(castor_bench PRIVATE castor::render castor::app)
endif()

# The benchmarks' own robot variants and MuJoCo twin are checked here (the lean step's equality
# with Bullet's own, which the benchmarks rely on, is tests/reference/test_multibody_stepper.cpp).
if(CASTOR_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(castor_bench_tests test_robot_variants.cpp robot_variants.cpp bullet_world.cpp)
  target_link_libraries(castor_bench_tests PRIVATE castor::bullet GTest::gtest castor_test_main)
  target_compile_definitions(castor_bench_tests PRIVATE CASTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
    target_sources(castor_bench_tests PRIVATE mujoco_swimmer.cpp test_mujoco_swimmer.cpp)
    target_include_directories(castor_bench_tests SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
    target_link_libraries(castor_bench_tests PRIVATE ${MUJOCO_LIBRARY})
  endif()
  gtest_discover_tests(castor_bench_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS castor_bench_tests)
endif()

# CI runs the whole suite once, briefly, so it cannot rot (it does not judge the speed). A
# benchmark that reports an error (a diverged simulation) fails the test.
if(CASTOR_BUILD_TESTS)
  add_test(NAME castor_bench_smoke COMMAND castor_bench --benchmark_min_time=0.01)
  set_tests_properties(castor_bench_smoke PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 120 LABELS castor_bench)
endif()
