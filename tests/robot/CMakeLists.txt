# plugin/src/robot: the URDF loader, package:// URIs, forward kinematics.
castor_add_test(castor_robot_tests
  SOURCES
    test_kinematics.cpp
    test_package_uri.cpp
    test_urdf_loader.cpp
  LIBS castor::core)
