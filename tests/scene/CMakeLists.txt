# plugin/src/scene: the loader (shipped scenes, overrides, validation), ballast, the load cache,
# the coefficient tables, castor cfd's hull coefficients; docs/scene_keys.md against the loader, and the first release's scenes
# (tests/corpus/first_release) loading and running through castor.
castor_add_test(castor_scene_tests
  SOURCES test_scene_loader.cpp test_ballast.cpp test_coefficient_table_file.cpp test_scene_keys_doc.cpp test_first_release.cpp test_load_cache.cpp test_hull_coefficients.cpp
          ${PROJECT_SOURCE_DIR}/tests/reliability/child_process.cpp
  LIBS castor::core nlohmann_json::nlohmann_json)
target_include_directories(castor_scene_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/reliability)
add_dependencies(castor_scene_tests castor)
