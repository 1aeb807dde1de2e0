# plugin/src/dynamics: the Newton-Euler recursion.
castor_add_test(castor_dynamics_tests
  SOURCES
    test_newton_euler.cpp
  LIBS castor::core)
