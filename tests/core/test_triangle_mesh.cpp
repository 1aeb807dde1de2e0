// Tests plugin/src/mesh/triangle_mesh.cpp: volume and centroid by the divergence theorem, on the
// closed solids of primitives.hpp.
#include "castor/mesh/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "castor/core/errors.hpp"
#include "castor/mesh/primitives.hpp"

using namespace castor;
using namespace castor::mesh;

namespace {

TriangleMesh translated(TriangleMesh m, const Vec3& by) {
  for (Vec3& v : m.vertices) v += by;
  return m;
}

TriangleMesh box(const Vec3& lo, const Vec3& hi) { return translated(boxMesh(hi - lo), 0.5 * (lo + hi)); }

TriangleMesh sphere(double r, const Vec3& c, int n_lat, int n_lon) { return translated(sphereMesh(r, n_lat, n_lon), c); }

void writeObj(const std::string& path, const TriangleMesh& m) {
  std::ofstream f(path);
  for (const Vec3& v : m.vertices) f << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : m.triangles) f << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

}  // namespace

TEST(MeshVolume, BoxMatchesItsFormula) {
  const TriangleMesh m = box(Vec3(-0.13, 0.02, -0.4), Vec3(0.21, 0.37, 0.05));
  EXPECT_EQ(closednessProblem(m), "");
  const VolumeProperties p = volumeProperties(m);
  EXPECT_NEAR(p.volume_m3, 0.34 * 0.35 * 0.45, 1e-14);
  EXPECT_TRUE(p.centroid.isApprox(Vec3(0.04, 0.195, -0.175), 1e-12));
}

TEST(MeshVolume, SphereConvergesToItsFormula) {
  const double r = 0.17;
  const Vec3 c(0.3, -0.1, 0.05);
  const VolumeProperties coarse = volumeProperties(sphere(r, c, 16, 32));
  const VolumeProperties fine = volumeProperties(sphere(r, c, 64, 128));
  const double exact = 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_LT(std::abs(fine.volume_m3 - exact), std::abs(coarse.volume_m3 - exact));
  EXPECT_NEAR(fine.volume_m3, exact, 2e-3 * exact);
  EXPECT_TRUE(fine.centroid.isApprox(c, 1e-9));
}

TEST(MeshVolume, OpenOrMisorientedMeshesAreRejected) {
  TriangleMesh m = box(Vec3::Zero(), Vec3::Ones());
  m.triangles.pop_back();
  EXPECT_NE(closednessProblem(m).find("not closed"), std::string::npos);
  TriangleMesh flipped = box(Vec3::Zero(), Vec3::Ones());
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_NE(closednessProblem(flipped), "");
}

TEST(MeshVolume, LoadsFilesAndNamesThemInErrors) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string pid = std::to_string(::getpid());  // two test runs on one machine never share a file
  const std::string closed = (dir / ("castor_box_" + pid + ".obj")).string(),
                    open = (dir / ("castor_open_" + pid + ".obj")).string();
  writeObj(closed, box(Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.3)));
  TriangleMesh m = box(Vec3::Zero(), Vec3::Ones());
  m.triangles.resize(10);
  writeObj(open, m);
  EXPECT_NEAR(closedMeshVolume(closed).volume_m3, 0.006, 1e-9);
  EXPECT_NEAR(closedMeshVolume(closed, Vec3(2, 1, 1)).volume_m3, 0.012, 1e-9);
  try {
    closedMeshVolume(open);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(open), std::string::npos);
  }
  EXPECT_THROW(closedMeshVolume((dir / "castor_missing.obj").string()), InputError);
}

TEST(MeshVolume, ShippedHullIsClosed) {
  const VolumeProperties p = closedMeshVolume(std::string(CASTOR_SOURCE_DIR) + "/meshes/body.obj");
  EXPECT_GT(p.volume_m3, 0.003);
  EXPECT_LT(p.volume_m3, 0.0042);
}
