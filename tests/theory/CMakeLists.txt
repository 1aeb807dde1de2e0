# Theory model, its comparison with the reference, and the comparison numbers (issue 3).
castor_add_test(theory_tests
  SOURCES
    newton_euler_test.cpp
    posture_kinematics_test.cpp
    posture_dynamics_test.cpp
    theory_simulation_test.cpp
    body_frame_dynamics_test.cpp
    theory_vs_reference_test.cpp
    comparison_test.cpp
    run_comparison_test.cpp
  LIBS castor::bullet castor::core nlohmann_json::nlohmann_json)
