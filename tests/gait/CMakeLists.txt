# plugin/src/gait: the gait's joint trajectories and web schedule.
castor_add_test(castor_gait_tests
  SOURCES
    test_gait.cpp
  LIBS castor::core)
