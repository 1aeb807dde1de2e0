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

mesh::TriangleMesh boxMesh(const Vec3& size) {
  mesh::TriangleMesh m;
  const Vec3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 4 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 1 ? h.z() : -h.z());
  m.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                 {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  return m;
}

mesh::TriangleMesh sphereMesh(double r, int n_lat, int n_lon) {
  mesh::TriangleMesh m;
  m.vertices.emplace_back(0, 0, r);
  for (int i = 1; i < n_lat; ++i)
    for (int j = 0; j < n_lon; ++j) {
      const double th = M_PI * i / n_lat, ph = 2 * M_PI * j / n_lon;
      m.vertices.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  m.vertices.emplace_back(0, 0, -r);
  const int last = static_cast<int>(m.vertices.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * n_lon + (j % n_lon); };
  for (int j = 0; j < n_lon; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < n_lat - 1; ++i)
    for (int j = 0; j < n_lon; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < n_lon; ++j) m.triangles.push_back({last, ring(n_lat - 1, j + 1), ring(n_lat - 1, j)});
  return m;
}

mesh::TriangleMesh cylinderMesh(double r, double z0, double z1, int n) {
  mesh::TriangleMesh m;
  for (int j = 0; j < n; ++j) {
    const double ph = 2 * M_PI * j / n;
    m.vertices.emplace_back(r * std::cos(ph), r * std::sin(ph), z0);
    m.vertices.emplace_back(r * std::cos(ph), r * std::sin(ph), z1);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, z0);
  m.vertices.emplace_back(0, 0, z1);
  const int top = bottom + 1;
  for (int j = 0; j < n; ++j) {
    const int a0 = 2 * j, a1 = 2 * j + 1, b0 = 2 * ((j + 1) % n), b1 = b0 + 1;
    m.triangles.push_back({a0, b0, b1});
    m.triangles.push_back({a0, b1, a1});
    m.triangles.push_back({bottom, b0, a0});
    m.triangles.push_back({top, a1, b1});
  }
  return m;
}

mesh::TriangleMesh coneMesh(double r, double height, int n) {
  mesh::TriangleMesh m;
  for (int j = 0; j < n; ++j) {
    const double ph = 2 * M_PI * j / n;
    m.vertices.emplace_back(r * std::cos(ph), r * std::sin(ph), 0.0);
  }
  const int base = n, tip = n + 1;
  m.vertices.emplace_back(0, 0, 0);
  m.vertices.emplace_back(0, 0, height);
  for (int j = 0; j < n; ++j) {
    const int a = j, b = (j + 1) % n;
    m.triangles.push_back({a, b, tip});
    m.triangles.push_back({base, b, a});
  }
  return m;
}

}  // namespace castor::render::detail
