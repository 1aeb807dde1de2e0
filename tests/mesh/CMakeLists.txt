# plugin/src/mesh: triangle meshes' volume and centroid.
castor_add_test(castor_mesh_tests
  SOURCES
    test_triangle_mesh.cpp
  LIBS castor::core)
