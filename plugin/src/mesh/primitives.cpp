#include "castor/mesh/primitives.hpp"

#include <cmath>

namespace castor::mesh {

TriangleMesh boxMesh(const Vec3& size) {
  TriangleMesh m;
  const Vec3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 4 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 1 ? h.z() : -h.z());
  m.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                 {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  return m;
}

TriangleMesh sphereMesh(double r, int n_lat, int n_lon) {
  TriangleMesh m;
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

TriangleMesh cylinderMesh(double r, double z0, double z1, int n) {
  TriangleMesh m;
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

TriangleMesh coneMesh(double r, double height, int n) {
  TriangleMesh m;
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

}  // namespace castor::mesh
