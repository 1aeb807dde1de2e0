# castor validate: the cases pass on the shipped build, and each fails when its input is made wrong.
castor_add_test(castor_validation_tests
  SOURCES
    test_suite.cpp
    test_signals.cpp
    test_sensitivity.cpp
    test_command.cpp
  LIBS castor::validation castor::app nlohmann_json::nlohmann_json)
target_include_directories(castor_validation_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugin/src/validation)
