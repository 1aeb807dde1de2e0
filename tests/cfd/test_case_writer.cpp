// Tests plugin/src/cfd/case_writer.cpp and body_geometry.cpp: a case's files carry its inputs,
// its hash changes with them and only with them, the mesh's box and cells are what the grid says,
// and the prescribed motion starts from rest and reaches its amplitude.
#include "castor/cfd/case_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "castor/cfd/body_geometry.hpp"
#include "castor/cfd/foam_text.hpp"
#include "castor/mesh/triangle_mesh.hpp"

using namespace castor;
using namespace castor::cfd;

namespace {

CfdCase sphereCase() {
  CfdCase c;
  c.id = "sphere-Re10000-g1";
  c.body = sphereBody(0.1);
  c.velocity_B = Vec3(0.1, 0.0, 0.0);
  c.density_kgm3 = 998.2;
  c.kinematic_viscosity_m2ps = 1.0034e-6;
  return c;
}

// The number after `key` in a dictionary's text.
double entry(const std::string& text, const std::string& key) {
  std::smatch m;
  const std::regex re("\\b" + key + "\\s+([-0-9.e+]+);");
  if (!std::regex_search(text, m, re)) throw std::runtime_error("no " + key);
  return std::stod(m[1]);
}

}  // namespace

TEST(CaseWriter, FilesCarryTheInputs) {
  const CfdCase c = sphereCase();
  const CaseFiles f = caseFiles(c);
  for (const char* name :
       {"system/blockMeshDict", "system/snappyHexMeshDict", "system/controlDict", "system/fvSchemes", "system/fvSolution",
        "system/surfaceFeatureExtractDict", "constant/transportProperties", "constant/turbulenceProperties",
        "constant/triSurface/body.stl", "0/U", "0/p", "0/k", "0/omega", "0/nut"})
    EXPECT_TRUE(f.count(name)) << name;
  EXPECT_FALSE(f.count("constant/dynamicMeshDict"));  // steady: the mesh stays
  EXPECT_EQ(entry(f.at("constant/transportProperties"), "nu"), 1.0034e-6);
  EXPECT_EQ(entry(f.at("system/controlDict"), "rhoInf"), 998.2);
  EXPECT_NE(f.at("system/controlDict").find("application     simpleFoam"), std::string::npos);
  EXPECT_NE(f.at("0/U").find("uniform (-0.1 0 0)"), std::string::npos);  // the water streams past at -velocity
  EXPECT_NE(f.at("constant/turbulenceProperties").find("kOmegaSST"), std::string::npos);
  // k = 3/2 (I V)^2 of the stream, omega = k / (nu_t/nu nu).
  const double k = 1.5 * std::pow(0.01 * 0.1, 2);
  EXPECT_NEAR(entry(f.at("0/k"), "internalField   uniform"), k, 1e-18);
  EXPECT_NEAR(entry(f.at("0/omega"), "internalField   uniform"), k / 1.0034e-6, 1e-9);
}

TEST(CaseWriter, TheHashIsTheInputs) {
  const CfdCase c = sphereCase();
  const std::string h = caseHash(caseFiles(c));
  EXPECT_EQ(h.size(), 64u);
  EXPECT_EQ(h, caseHash(caseFiles(sphereCase())));  // the same case, the same hash
  CfdCase d = c;
  d.kinematic_viscosity_m2ps *= 1.0 + 1e-12;
  EXPECT_NE(caseHash(caseFiles(d)), h);
  d = c;
  d.grid.level = 2;
  EXPECT_NE(caseHash(caseFiles(d)), h);
  d = c;
  d.id = "another-name";  // the name is not an input
  EXPECT_EQ(caseHash(caseFiles(d)), h);
}

TEST(CaseWriter, TheBoxHoldsWholeCubicCells) {
  CfdCase c = sphereCase();
  for (int level : {0, 1, 2}) {
    c.grid.level = level;
    const GridSizes g = gridSizes(c);
    EXPECT_NEAR(g.surface_m, 0.1 / (64.0 * std::pow(1.4, level - 1)), 1e-15);
    EXPECT_NEAR(g.background_m, 16.0 * g.surface_m, 1e-15);
    const std::string bm = caseFiles(c).at("system/blockMeshDict");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(bm, m, std::regex(R"(\((\d+) (\d+) (\d+)\) simpleGrading)")));
    const int nx = std::stoi(m[1]), ny = std::stoi(m[2]), nz = std::stoi(m[3]);
    // 3 L ahead, 6 L behind, 3 L to each side, rounded up to whole cells.
    EXPECT_EQ(nx, static_cast<int>(std::ceil(9.0 * 0.1 / g.background_m - 1e-9)));
    EXPECT_EQ(ny, static_cast<int>(std::ceil(6.0 * 0.1 / g.background_m - 1e-9)));
    EXPECT_EQ(nz, ny);
  }
}

TEST(CaseWriter, TheMotionStartsFromRestAndReachesItsAmplitude) {
  Oscillation o;
  o.dof = 4;
  o.amplitude = 0.17;
  o.frequency_hz = 0.83;
  o.ramp_cycles = 1.0;
  const double T = 1.0 / o.frequency_hz, h = 1e-6;
  EXPECT_EQ(oscillationDisplacement(o, 0.0), 0.0);
  // At rest at t = 0 (velocity and acceleration zero: the C2 ramp), the full sine after the ramp.
  EXPECT_NEAR((oscillationDisplacement(o, h) - oscillationDisplacement(o, 0.0)) / h, 0.0, 1e-6);
  for (double t : {1.1 * T, 1.6 * T, 2.37 * T})
    EXPECT_NEAR(oscillationDisplacement(o, t), 0.17 * std::sin(2 * M_PI * 0.83 * t), 1e-15);
  CfdCase c = sphereCase();
  c.velocity_B.setZero();
  c.model = FlowModel::laminar;
  c.oscillation = o;
  const CaseFiles f = caseFiles(c);
  ASSERT_TRUE(f.count("constant/dynamicMeshDict"));
  EXPECT_NE(f.at("constant/dynamicMeshDict").find("tabulated6DoFMotion"), std::string::npos);
  EXPECT_NE(f.at("system/controlDict").find("application     pimpleFoam"), std::string::npos);
  EXPECT_FALSE(f.count("0/k"));  // laminar
  EXPECT_NEAR(entry(f.at("system/controlDict"), "deltaT"), T / 200.0, 1e-15);
  // The table's rotation is in degrees about y, at every time step.
  const std::string table = f.at("constant/6DoF.dat");
  EXPECT_NE(table.find("(0 ((0 0 0) (0 0 0)))"), std::string::npos);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3 + 4 * 200 + 2);
}

TEST(BodyGeometry, CanonicalBodies) {
  const BodyGeometry s = sphereBody(0.1);
  EXPECT_NEAR(s.reference_area_m2, M_PI * 0.0025, 1e-15);
  EXPECT_TRUE(mesh::closednessProblem(s.surface_B).empty());
  EXPECT_NEAR(mesh::volumeProperties(s.surface_B).volume_m3, M_PI * 0.001 / 6.0, 0.01 * M_PI * 0.001 / 6.0);
  const BodyGeometry p = plateBody(0.1, 0.004);
  EXPECT_TRUE(p.sharp_edges);
  EXPECT_NEAR(p.extent_m.x(), 0.004, 1e-15);
  EXPECT_NEAR(p.reference_area_m2, 0.01, 1e-15);
}

TEST(FoamText, NumbersRoundTrip) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-7, 1e300, 2800.0}) EXPECT_EQ(std::stod(foamNumber(v)), v);
  EXPECT_EQ(foamNumber(-0.0), "0");
  EXPECT_THROW(foamNumber(NAN), std::invalid_argument);
}
