#pragma once
// A triangle mesh and its hydrostatic properties (physics.md 4.3): the closed body mesh gives the
// displaced volume and the centre of buoyancy, by the divergence theorem over its triangles.

#include <array>
#include <string>
#include <vector>

#include "castor/core/types.hpp"

namespace castor::mesh {

struct TriangleMesh {
  std::vector<Vec3> vertices;                 // m
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

struct VolumeProperties {
  double volume_m3 = 0.0;
  Vec3 centroid = Vec3::Zero();  // centre of volume: the centre of buoyancy when fully submerged
};

/// Signed-tetrahedron sums: V = 1/6 sum a.(b x c); centroid = sum V_t (a+b+c)/4 / V.
VolumeProperties volumeProperties(const TriangleMesh& mesh);

/// Empty when the mesh is closed and consistently oriented (every edge used exactly twice, once
/// in each direction); otherwise a sentence saying what is wrong.
std::string closednessProblem(const TriangleMesh& mesh);

/// Loads a mesh file with assimp (OBJ, STL, Collada, ...), every mesh placed by the file's node
/// transforms (which carry its units and up axis), joining identical vertices and applying `scale`.
/// Throws InputError naming the file if it is missing, unreadable or empty.
TriangleMesh loadMesh(const std::string& path, const Vec3& scale = Vec3::Ones());

/// What identifies a file's contents for caches: its size and modification time ("" if the file
/// cannot be examined).
std::string fileStamp(const std::string& path);

/// The vertices of loadMesh(path, scale) (MeshCache keeps them for many loads); InputError as
/// loadMesh.
std::vector<Vec3> meshVertices(const std::string& path, const Vec3& scale = Vec3::Ones());

/// Loads a mesh that must be closed, with positive volume; InputError otherwise (MeshCache keeps
/// the result for many loads).
VolumeProperties closedMeshVolume(const std::string& path, const Vec3& scale = Vec3::Ones());

/// Empty when the water a buoyancy mesh displaces, rho V, is plausible for a link of `mass_kg`
/// (between a tenth and ten times it); otherwise a sentence giving both and the likely cause
/// (a mesh in millimetres, a wrong scale). A link without mass is not checked.
std::string displacementProblem(double volume_m3, double density_kgm3, double mass_kg, const std::string& link);

}  // namespace castor::mesh
