#include "mesh_geometry.hpp"

#include <meshoptimizer.h>

#include <cmath>
#include <cstring>
#include <map>

namespace castor::render::detail {

void appendTriangles(const mesh::TriangleMesh& m, double crease_angle_rad, std::vector<GpuVertex>& vertices,
                     std::vector<unsigned>& indices) {
  // Area-weighted face normals (the cross product's length is twice the area).
  std::vector<Vec3> face_n(m.triangles.size());
  std::vector<std::vector<int>> faces_at(m.vertices.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    face_n[f] = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    for (int k = 0; k < 3; ++k) faces_at[t[k]].push_back(static_cast<int>(f));
  }
  const double cos_crease = std::cos(crease_angle_rad);
  // Key: the vertex's bytes; only exact duplicates merge.
  std::map<std::array<float, 6>, unsigned> index_of;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const Vec3 nf = face_n[f].normalized();
    for (int k = 0; k < 3; ++k) {
      const int v = m.triangles[f][k];
      Vec3 n = Vec3::Zero();
      for (int g : faces_at[v])
        if (face_n[g].normalized().dot(nf) >= cos_crease) n += face_n[g];
      n = n.norm() > 0.0 ? n.normalized() : nf;
      const Vec3& p = m.vertices[v];
      const std::array<float, 6> key{float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())};
      auto [it, inserted] = index_of.emplace(key, static_cast<unsigned>(vertices.size()));
      if (inserted) vertices.push_back({{key[0], key[1], key[2]}, {key[3], key[4], key[5]}});
      indices.push_back(it->second);
    }
  }
}

mesh::TriangleMesh simplifiedForDisplay(const mesh::TriangleMesh& m, double tolerance_m) {
  if (tolerance_m <= 0.0 || m.triangles.empty()) return m;
  std::vector<float> positions;
  positions.reserve(3 * m.vertices.size());
  for (const Vec3& v : m.vertices) positions.insert(positions.end(), {float(v.x()), float(v.y()), float(v.z())});
  std::vector<unsigned> in;
  in.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) in.push_back(static_cast<unsigned>(t[k]));
  const float scale = meshopt_simplifyScale(positions.data(), m.vertices.size(), 3 * sizeof(float));
  if (!(scale > 0.0f)) return m;
  std::vector<unsigned> out(in.size());
  const std::size_t n = meshopt_simplify(out.data(), in.data(), in.size(), positions.data(), m.vertices.size(), 3 * sizeof(float),
                                         0, static_cast<float>(tolerance_m) / scale, 0, nullptr);
  if (n == 0) return m;
  mesh::TriangleMesh r;
  r.vertices = m.vertices;  // unused ones are harmless: only indexed corners are drawn
  for (std::size_t i = 0; i + 2 < n; i += 3)
    r.triangles.push_back({static_cast<int>(out[i]), static_cast<int>(out[i + 1]), static_cast<int>(out[i + 2])});
  return r;
}

}  // namespace castor::render::detail
