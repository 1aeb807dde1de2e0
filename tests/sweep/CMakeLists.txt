# Sweeps: the sweep file and its runs (unit), the local engine through the real binary
# (resume after kill -9, signals, retries, shards, collect), and the cluster engines for real.
castor_add_test(castor_sweep_tests
  SOURCES test_sweep_spec.cpp test_sweep_runner.cpp ${PROJECT_SOURCE_DIR}/tests/reliability/child_process.cpp
  LIBS castor::app nlohmann_json::nlohmann_json)
target_include_directories(castor_sweep_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/reliability)
add_dependencies(castor_sweep_tests castor)

# Slurm (munged, slurmctld, slurmd for one node on 127.0.0.1) and Dask (a scheduler and two
# workers on 127.0.0.1), started from a scratch folder and stopped by their pids. Label
# `cluster`: the default stage of CI runs them, the sanitize stage does not (CMakePresets.json).
add_test(NAME SweepOnSlurm COMMAND ${PROJECT_SOURCE_DIR}/tests/sweep/slurm_test.sh $<TARGET_FILE:castor> ${PROJECT_SOURCE_DIR})
add_test(NAME SweepOnDask COMMAND ${PROJECT_SOURCE_DIR}/tests/sweep/dask_test.sh $<TARGET_FILE:castor> ${PROJECT_SOURCE_DIR})
set_tests_properties(SweepOnSlurm SweepOnDask PROPERTIES LABELS cluster TIMEOUT 240 RUN_SERIAL TRUE)
