# plugin/src/io: run folders and their lock, the CSV reader, SHA-256, the paper's published figures.
castor_add_test(castor_io_tests
  SOURCES
    test_csv_reader.cpp
    test_folder_lock.cpp
    test_paper_results.cpp
    test_run_folder.cpp
    test_sha256.cpp
  LIBS castor::core nlohmann_json::nlohmann_json)
