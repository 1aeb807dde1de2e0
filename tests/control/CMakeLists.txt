# plugin/src/control: the controllers and the gait modulation.
castor_add_test(castor_control_tests
  SOURCES
    test_controllers.cpp
    test_gait_modulation.cpp
  LIBS castor::core)
