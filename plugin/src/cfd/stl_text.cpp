#include "castor/cfd/stl_text.hpp"

#include <stdexcept>

#include "castor/cfd/foam_text.hpp"

namespace castor::cfd {

std::string stlText(const mesh::TriangleMesh& m, const std::string& solid_name) {
  std::string s = "solid " + solid_name + "\n";
  const int nv = static_cast<int>(m.vertices.size());
  for (const auto& t : m.triangles) {
    for (int i : t)
      if (i < 0 || i >= nv)
        throw std::invalid_argument("a triangle names vertex " + std::to_string(i) + " of " + std::to_string(nv));
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const Vec3 cross = (b - a).cross(c - a);
    if (!(cross.norm() > 0.0)) throw std::invalid_argument("a triangle of the surface has no area");
    const Vec3 normal = cross.normalized();
    s += " facet normal " + foamNumber(normal.x()) + " " + foamNumber(normal.y()) + " " + foamNumber(normal.z()) +
         "\n  outer loop\n";
    for (const Vec3* p : {&a, &b, &c})
      s += "   vertex " + foamNumber(p->x()) + " " + foamNumber(p->y()) + " " + foamNumber(p->z()) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid " + solid_name + "\n";
}

}  // namespace castor::cfd
