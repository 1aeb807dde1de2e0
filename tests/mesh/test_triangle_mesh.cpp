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

namespace {

// A Collada file with a 100 mm cube written in millimetres (<unit meter="0.001">), placed by two
// nested nodes: one translated by (300, 0, 0) mm, and inside it one turned 90 degrees about z
// and translated by (0, 200, 0) mm, so the cube's centre is at (0.3, 0.2, 0) m. Z_UP, as ROS
// writes them.
std::string colladaCube(const std::string& mirror) {
  std::string positions;
  for (int i = 0; i < 8; ++i)
    positions += std::to_string((i & 4) ? 50 : -50) + " " + std::to_string((i & 2) ? 50 : -50) + " " +
                 std::to_string((i & 1) ? 50 : -50) + " ";
  // Outward triangles of the cube with vertex index 4 ix + 2 iy + iz.
  const std::string triangles = "0 1 3 0 3 2 4 6 7 4 7 5 0 4 5 0 5 1 2 3 7 2 7 6 0 2 6 0 6 4 1 5 7 1 7 3";
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="cube" name="cube"><mesh>
      <source id="cube-pos"><float_array id="cube-pos-array" count="24">)" +
         positions + R"(</float_array>
        <technique_common><accessor source="#cube-pos-array" count="8" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="cube-vtx"><input semantic="POSITION" source="#cube-pos"/></vertices>
      <triangles count="12"><input semantic="VERTEX" source="#cube-vtx" offset="0"/><p>)" +
         triangles + R"(</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="outer"><translate>300 0 0</translate>
        <node id="inner"><translate>0 200 0</translate><rotate>0 0 1 90</rotate>)" +
         mirror + R"(
          <instance_geometry url="#cube"/>
        </node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

}  // namespace

TEST(MeshVolume, ColladaUnitsAndNodeTransformsAreApplied) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string pid = std::to_string(::getpid());
  for (const std::string mirror : {"", "<scale>1 -1 1</scale>"}) {
    const std::string path = (dir / ("castor_cube_mm_" + pid + ".dae")).string();
    std::ofstream(path) << colladaCube(mirror);
    const VolumeProperties p = closedMeshVolume(path);
    // assimp reads and transforms in single precision: agreement to about 1e-7 relative.
    EXPECT_NEAR(p.volume_m3, 1e-3, 1e-9) << mirror;  // (0.1 m)^3, not (100 m)^3
    EXPECT_LT((p.centroid - Vec3(0.3, 0.2, 0.0)).norm(), 1e-6) << p.centroid.transpose();
    std::filesystem::remove(path);
  }
}

TEST(MeshVolume, DisplacementImplausibleForTheLinkIsReported) {
  EXPECT_EQ(displacementProblem(0.004, 1000.0, 4.2, "body"), "");
  EXPECT_EQ(displacementProblem(0.004, 1000.0, 0.41, "body"), "");   // 9.8 times
  EXPECT_EQ(displacementProblem(0.004, 1000.0, 39.0, "body"), "");   // 0.103 times
  EXPECT_EQ(displacementProblem(1.0, 1000.0, 0.0, "massless"), "");  // nothing to compare with
  EXPECT_EQ(displacementProblem(8e6, 1000.0, 3.28, "body"),
            "the mesh encloses 8e+06 m^3, which displaces 8e+09 kg of water (density 1000 kg/m^3) for link 'body' of "
            "3.28 kg: 2.439e+09 times its mass, expected between 0.1 and 10 (is the mesh in other units, such as "
            "millimetres, or its scale wrong?)");
  EXPECT_NE(displacementProblem(1e-5, 1000.0, 3.28, "body"), "");  // 0.003 times
}
