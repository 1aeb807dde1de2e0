# castor cfd: the case writer, a finished case kept, the readers of OpenFOAM's output, the fits and the study file (unit),
# and through the real binary with the real OpenFOAM: a coarse case end to end, the missing-OpenFOAM
# and diverged-case errors (label cfd).
castor_add_test(castor_cfd_tests
  SOURCES test_force_history.cpp test_harmonic.cpp test_grid_convergence.cpp test_coefficient_fit.cpp test_convergence.cpp
          test_case_writer.cpp test_study.cpp test_case_run.cpp test_study_report.cpp test_web_trajectory.cpp test_web_law.cpp test_web_fit.cpp
  LIBS castor::cfd)

# Through the binary, with OpenFOAM: about a minute on 2 idle cores (the coarse sphere 40 s of it).
castor_add_test(castor_cfd_command_tests
  SOURCES test_cfd_command.cpp ${PROJECT_SOURCE_DIR}/tests/reliability/child_process.cpp
  LIBS castor::cfd nlohmann_json::nlohmann_json)
target_include_directories(castor_cfd_command_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/reliability)
add_dependencies(castor_cfd_command_tests castor)
