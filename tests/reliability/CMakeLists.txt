# Reliability: bad input through the real binary, stability criteria, and how runs end
# (determinism, divergence, signals, write-then-rename).
castor_add_test(castor_reliability_tests
  SOURCES test_bad_input.cpp test_run_behaviour.cpp test_stability.cpp child_process.cpp test_finite_records.cpp
          test_run_folder.cpp
  LIBS castor::app nlohmann_json::nlohmann_json)
# Editing the corpus table re-runs test discovery (the cases are listed from it).
set_source_files_properties(test_bad_input.cpp PROPERTIES
  OBJECT_DEPENDS ${PROJECT_SOURCE_DIR}/tests/corpus/expected_errors.txt)
