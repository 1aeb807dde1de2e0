castor_add_test(castor_reference_tests
  SOURCES
    test_reference_world.cpp
    test_hydro_plugin.cpp
    test_run.cpp
  LIBS castor::app)
