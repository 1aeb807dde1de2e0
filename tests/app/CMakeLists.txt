# plugin/src/app: castor run's pipeline (RunSession, the records, the checks, the control loop,
# the theory alone, the comparison through the command line), trim, castor modes, and rendering a
# run (with the renderer).
castor_add_test(castor_app_tests
  SOURCES
    test_control_run.cpp
    test_modes.cpp
    test_run.cpp
    test_run_comparison.cpp
    test_run_session.cpp
    test_run_theory_alone.cpp
    test_sensors_run.cpp
    test_trim.cpp
  LIBS castor::validation castor::app nlohmann_json::nlohmann_json)
# castor modes' tests build the validation's lone hull (hull_scene.hpp is castor::validation's own).
target_include_directories(castor_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugin/src/validation)
add_dependencies(castor_app_tests castor)
if(TARGET castor_render)
  pkg_check_modules(APP_TEST_LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)
  target_sources(castor_app_tests PRIVATE test_render_run.cpp)
  target_link_libraries(castor_app_tests PRIVATE castor::render PkgConfig::APP_TEST_LIBAV)
endif()
