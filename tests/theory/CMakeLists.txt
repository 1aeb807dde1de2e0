# plugin/src/theory: the analytic model, and against the reference (its own robot and a
# four-legged one).
castor_add_test(castor_theory_tests
  SOURCES
    test_posture_kinematics.cpp
    test_posture_dynamics.cpp
    test_theory_simulation.cpp
    test_body_frame_dynamics.cpp
    test_theory_vs_reference.cpp
    test_four_flipper_robot.cpp
  LIBS castor::bullet castor::core nlohmann_json::nlohmann_json)
