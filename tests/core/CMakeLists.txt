# plugin/src/core: Euler angles, file checks, prefaulted buffers, the nearest known name.
castor_add_test(castor_core_tests
  SOURCES
    test_euler.cpp
    test_file_checks.cpp
    test_nearest_name.cpp
    test_prefault.cpp
  LIBS castor::core)
