#pragma once
// Triangle soups for the GPU: positions and normals per triangle corner. Normals are smoothed
// across edges flatter than a crease angle, so the hull looks round and the foot's edges stay sharp.

#include <vector>

#include "castor/mesh/triangle_mesh.hpp"

namespace castor::render::detail {

struct GpuVertex {
  float position[3];
  float normal[3];
};

/// Appends the mesh to an indexed vertex buffer: corners that share a position and a normal
/// share a vertex (so the vertex shader runs once for them).
void appendTriangles(const mesh::TriangleMesh& m, double crease_angle_rad, std::vector<GpuVertex>& vertices,
                     std::vector<unsigned>& indices);

/// A lighter copy of a closed mesh for drawing: triangles merged wherever the surface moves by
/// less than `tolerance_m` (meshoptimizer's quadric simplifier, topology kept). The physics never
/// sees this copy. tolerance_m <= 0: the mesh unchanged.
mesh::TriangleMesh simplifiedForDisplay(const mesh::TriangleMesh& m, double tolerance_m);

}  // namespace castor::render::detail
