# plugin/src/analysis: posture statistics and the comparison of two records.
castor_add_test(castor_analysis_tests
  SOURCES
    test_comparison.cpp
    test_posture_stats.cpp
  LIBS castor::core)
