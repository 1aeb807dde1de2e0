# Theory model, its comparison with the reference, and the comparison numbers.
castor_add_test(theory_tests
  SOURCES
    test_newton_euler.cpp
    test_posture_kinematics.cpp
    test_posture_dynamics.cpp
    test_theory_simulation.cpp
    test_body_frame_dynamics.cpp
    test_theory_vs_reference.cpp
    test_comparison.cpp
    test_run_comparison.cpp
    test_four_flipper_robot.cpp
  LIBS castor::bullet castor::core nlohmann_json::nlohmann_json)
