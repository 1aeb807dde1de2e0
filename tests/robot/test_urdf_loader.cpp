// Tests plugin/src/robot/urdf_loader.cpp: URDF parsing and validation.
#include "castor/robot/urdf_loader.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/mesh/triangle_mesh.hpp"
#include "castor/robot/urdf_cache.hpp"

using namespace castor;
using namespace castor::robot;

namespace {

std::string urdfLink(const std::string& name,
                     const std::string& inertia = "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"",
                     double mass = 1.0) {
  return "<link name=\"" + name + "\"><inertial><mass value=\"" + std::to_string(mass) + "\"/><inertia " + inertia +
         "/></inertial></link>";
}
std::string urdfJoint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"0 0 -0.1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
         "velocity=\"1\"/></joint>";
}
std::string urdfRobot(const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; }

std::string errorOf(const std::string& xml) {
  try {
    parseUrdf(xml, "test.urdf", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(UrdfLoader, LoadsTheShippedRobot) {
  const RobotModel m = loadUrdf(std::string(CASTOR_SOURCE_DIR) + "/meshes/beaver.urdf");
  EXPECT_EQ(m.links[0].name, "body");
  EXPECT_EQ(m.joints.size(), 10u);
  EXPECT_NEAR(m.totalMass_kg(), 4.2, 1e-9);  // paper sec. 2.1
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    EXPECT_EQ(m.joints[j].child_link, static_cast<int>(j) + 1);
    EXPECT_LT(m.joints[j].parent_link, m.joints[j].child_link);
    EXPECT_TRUE(m.joints[j].axis_J.isApprox(Vec3::UnitY()));  // lateral axes (physics.md 1)
  }
  EXPECT_GE(m.jointIndex("left_ankle"), 0);
  EXPECT_FALSE(m.links[0].visuals.empty());
}

TEST(UrdfLoader, FixedJointsAreMergedIntoTheParent) {
  const std::string xml = urdfRobot(urdfLink("a") + urdfJoint("f", "fixed", "a", "b") +
                                    urdfLink("b", "ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"", 3.0));
  const RobotModel m = parseUrdf(xml, "t.urdf", ".");
  ASSERT_EQ(m.links.size(), 1u);
  EXPECT_NEAR(m.links[0].inertial.mass_kg, 4.0, 1e-12);
  EXPECT_TRUE(m.links[0].inertial.com_L.isApprox(Vec3(0, 0, -0.075), 1e-12));
  // Parallel axis: 0.01 + 1 (0.075)^2 + 0.02 + 3 (0.025)^2 about x.
  EXPECT_NEAR(m.links[0].inertial.inertia_com_L(0, 0), 0.01 + 0.075 * 0.075 + 0.02 + 3 * 0.025 * 0.025, 1e-12);
}

TEST(UrdfLoader, RejectsBadRobotsWithAMessage) {
  EXPECT_NE(errorOf("<robot name=\"r\"><link name=\"a\"></robot>").find("not a valid URDF"), std::string::npos);
  EXPECT_NE(errorOf(urdfRobot(urdfLink("a") + urdfJoint("j", "revolute", "a", "missing"))).find("test.urdf"), std::string::npos);
  EXPECT_NE(
      errorOf(urdfRobot(urdfLink("a", "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"", 0.0))).find("mass"),
      std::string::npos);
  EXPECT_NE(errorOf(urdfRobot(urdfLink("a", "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"-0.01\" iyz=\"0\" izz=\"0.01\"")))
                .find("positive definite"),
            std::string::npos);
  EXPECT_NE(
      errorOf(urdfRobot(urdfLink("a", "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.05\""))).find("triangle"),
      std::string::npos);
  EXPECT_NE(errorOf(urdfRobot(urdfLink("a") + urdfJoint("p", "prismatic", "a", "b") + urdfLink("b"))).find("prismatic"),
            std::string::npos);
  EXPECT_NE(errorOf(urdfRobot("<link name=\"a\"/>")).find("no <inertial>"), std::string::npos);
}

// TinyXML, under urdfdom, reads past the end of a text that ends in a UTF-8 lead byte (fuzz_urdf
// found it); the loader checks the encoding first and names the line.
TEST(UrdfLoader, RejectsTextThatIsNotUtf8AndNamesTheByte) {
  const std::string robot = urdfRobot(urdfLink("a"));
  EXPECT_EQ(errorOf(robot + "\n\xE9"),
            "test.urdf: line 2, byte 1: the text is not UTF-8 (byte 0xE9 does not start a complete UTF-8 character); a URDF must "
            "be UTF-8");
  EXPECT_NE(errorOf("<!-- caf\xE9 -->" + robot).find("line 1, byte 9: the text is not UTF-8 (byte 0xE9"), std::string::npos);
  // A lone continuation byte, an overlong '/', a surrogate, above U+10FFFF, a truncated emoji.
  for (const std::string bad : {"\x80", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xF0\x9F\x98"})
    EXPECT_NE(errorOf("<?xml version=\"1.0\"?>\n" + bad + robot).find("line 2, byte 1: the text is not UTF-8"), std::string::npos)
        << testing::PrintToString(bad);
  // Two-, three- and four-byte characters, a byte-order mark: accepted.
  EXPECT_EQ(errorOf("\xEF\xBB\xBF<!-- \xC3\xA9 \xE2\x82\xAC \xF0\x9F\xA6\xAB -->" + robot), "");
}

TEST(UrdfLoader, WarnsWhenAnInertiaCannotFitInTheLinksGeometry) {
  // The paper's M_RB (3-32) in this hull: 2.4-3.7 times what the body's mass can have in it.
  const RobotModel paper = loadUrdf(std::string(CASTOR_SOURCE_DIR) + "/meshes/beaver_paper_inertia.urdf");
  ASSERT_EQ(paper.warnings.size(), 3u);
  for (const char* axis : {"(about x)", "(about y)", "(about z)"}) {
    bool found = false;
    for (const auto& w : paper.warnings)
      found = found || (w.find(axis) != std::string::npos && w.find("link 'body'") != std::string::npos);
    EXPECT_TRUE(found) << axis;
  }
  EXPECT_NE(paper.warnings[0].find("principal inertia 0.138713 kg m^2"), std::string::npos) << paper.warnings[0];
  // The bound, m max(y^2 + z^2) over the hull's vertices about the centre of mass, independently.
  const Link& body = paper.links[0];
  double max_yz = 0.0;
  for (const Vec3& p : mesh::loadMesh(body.visuals[0].mesh_path).vertices)
    max_yz = std::max(max_yz, (p - body.inertial.com_L).tail<2>().squaredNorm());
  std::ostringstream bound;
  bound << "exceeds " << body.inertial.mass_kg * max_yz << " kg m^2";
  EXPECT_NE(paper.warnings[0].find(bound.str()), std::string::npos) << paper.warnings[0];
  // The shipped robot, from its mass layout: no warning.
  EXPECT_TRUE(loadUrdf(std::string(CASTOR_SOURCE_DIR) + "/meshes/beaver.urdf").warnings.empty());
}

TEST(UrdfLoader, TheInertiaBoundUsesPrimitivesAndPrincipalAxes) {
  // A 1 kg, 0.2 x 0.1 x 0.1 m box: a uniform box has I_xx = m (b^2 + c^2) / 12 = 0.00167; the bound
  // m max(y^2 + z^2) = 0.005. Rotated 30 degrees about z the principal axes are not the link's.
  auto robot = [](const std::string& inertia) {
    return "<robot name=\"r\"><link name=\"b\"><inertial><origin rpy=\"0 0 0.5235987756\"/><mass value=\"1\"/><inertia " +
           inertia +
           "/></inertial><visual><origin rpy=\"0 0 0.5235987756\"/><geometry><box size=\"0.2 0.1 "
           "0.1\"/></geometry></visual></link></robot>";
  };
  EXPECT_TRUE(parseUrdf(robot("ixx=\"0.00167\" ixy=\"0\" ixz=\"0\" iyy=\"0.00417\" iyz=\"0\" izz=\"0.00417\""), "t.urdf", ".")
                  .warnings.empty());
  const RobotModel m = parseUrdf(robot("ixx=\"0.006\" ixy=\"0\" ixz=\"0\" iyy=\"0.009\" iyz=\"0\" izz=\"0.009\""), "t.urdf", ".");
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("link 'b': principal inertia 0.006 kg m^2"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[0].find("exceeds 0.005 kg m^2"), std::string::npos) << m.warnings[0];
}

TEST(UrdfCache, AKeptRobotIsParsedAgainWhenItsTextNameOrMeshChanges) {
  // A 1 kg link whose inertia (I_xx = 0.004 kg m^2) fits a cube of half-width a only if
  // m max(y^2 + z^2) = 2 a^2 >= 0.004: it fits a = 0.05 m, not a = 0.04 m.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("castor_urdf_kept_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto writeCube = [&](double a) {
    std::ofstream obj(dir / "cube.obj");
    for (int i = 0; i < 8; ++i)
      obj << "v " << ((i & 1) ? a : -a) << " " << ((i & 2) ? a : -a) << " " << ((i & 4) ? a : -a) << "\n";
    obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  };
  const std::string xml =
      "<robot name=\"r\"><link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"0.004\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"0.004\" iyz=\"0\" izz=\"0.004\"/></inertial><visual><geometry><mesh filename=\"cube.obj\"/></geometry></visual>"
      "</link></robot>";
  writeCube(0.05);
  UrdfCache robots;
  mesh::MeshCache meshes;
  const std::string r = (dir / "r.urdf").string();
  const RobotModel fits = robots.parse(xml, r, dir.string(), meshes);
  EXPECT_TRUE(fits.warnings.empty());
  EXPECT_TRUE(robots.parse(xml, r, dir.string(), meshes).warnings.empty());
  // The same text under another name is another robot (its messages name that file).
  EXPECT_EQ(robots.parse(xml, (dir / "other.urdf").string(), dir.string(), meshes).source_path, (dir / "other.urdf").string());
  // The mesh shrinks (a new size): the kept robot and mesh are stale and the bound now fails, as
  // it does without the caches.
  writeCube(0.04123);
  const RobotModel shrunk = robots.parse(xml, r, dir.string(), meshes);
  ASSERT_EQ(shrunk.warnings.size(), 3u);
  EXPECT_NE(shrunk.warnings[0].find("exceeds"), std::string::npos) << shrunk.warnings[0];
  EXPECT_EQ(shrunk.warnings, parseUrdf(xml, r, dir.string()).warnings);
  // The same size and modification time is the same file to the caches: a cube edited so (its
  // old time put back) is still the one kept, and a plain parse reads the edit.
  const fs::file_time_type stamp = fs::last_write_time(dir / "cube.obj");
  writeCube(0.05001);  // as many digits as 0.04123: the same size
  fs::last_write_time(dir / "cube.obj", stamp);
  EXPECT_EQ(robots.parse(xml, r, dir.string(), meshes).warnings.size(), 3u);
  EXPECT_TRUE(parseUrdf(xml, r, dir.string()).warnings.empty());
  fs::remove_all(dir);
}
