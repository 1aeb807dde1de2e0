# plugin/src/hydro and plugin/include/castor/hydro: the force laws.
castor_add_test(castor_hydro_tests
  SOURCES
    test_added_mass.cpp
    test_body_cfd_fit.cpp
    test_body_load.cpp
    test_current.cpp
    test_foot_added_mass.cpp
    test_foot_coefficients.cpp
    test_foot_force.cpp
    test_hull_damping.cpp
    test_limb_drag.cpp
    test_link_loads.cpp
    test_munk_moment.cpp
    test_web_added_mass.cpp
  LIBS castor::core)
