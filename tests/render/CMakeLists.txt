# plugin/src/render: the renderer, video and stills, run loading (built with CASTOR_BUILD_RENDER).
if(NOT TARGET castor_render)
  return()
endif()
pkg_check_modules(TEST_LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)
castor_add_test(castor_render_tests
  SOURCES
    test_camera.cpp
    test_orbit_camera.cpp
    test_renderer.cpp
    test_video_writer.cpp
    test_run_data.cpp
    test_bounded_queue.cpp
    test_thread_cpu.cpp
  LIBS castor::app castor::render PkgConfig::TEST_LIBAV)
# bounded_queue.hpp is the renderer's own (not installed)
target_include_directories(castor_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugin/src/render)
