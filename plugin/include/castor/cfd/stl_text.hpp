#pragma once
// A triangle mesh as ASCII STL, the surface format snappyHexMesh reads: one facet per triangle
// with its outward unit normal, vertices in metres in their shortest round-trip form.

#include <string>

#include "castor/mesh/triangle_mesh.hpp"

namespace castor::cfd {

/// std::invalid_argument for a degenerate triangle (no normal) or an index out of range.
std::string stlText(const mesh::TriangleMesh& m, const std::string& solid_name);

}  // namespace castor::cfd
