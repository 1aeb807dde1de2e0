castor_add_test(castor_reference_tests
  SOURCES
    test_reference_simulation.cpp
    test_robot_water.cpp
    test_swimmer.cpp
    test_water.cpp
    test_tick_hooks.cpp
    test_joint_drive.cpp
    test_multibody_stepper.cpp
    test_web_counter_inertia.cpp
    # The worlds of several robots, with and without the fluid, that the benchmarks step too.
    ${PROJECT_SOURCE_DIR}/benchmarks/bullet_world.cpp
  LIBS castor::app)
target_include_directories(castor_reference_tests PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
