#pragma once
// Closed primitive meshes, triangles counter-clockwise seen from outside: the renderer's shapes
// for URDF box/sphere/cylinder visuals and arrows, and test solids with known volumes.

#include "castor/mesh/triangle_mesh.hpp"

namespace castor::mesh {

TriangleMesh boxMesh(const Vec3& size);                                 // centred
TriangleMesh sphereMesh(double radius, int n_lat, int n_lon);           // centred, UV sphere
TriangleMesh cylinderMesh(double radius, double z0, double z1, int n);  // along z
TriangleMesh coneMesh(double radius, double height, int n);             // base at z = 0, tip at z = height

}  // namespace castor::mesh
