// Tests plugin/src/robot/kinematics.cpp: forward kinematics and the composite inertia.
#include "castor/robot/kinematics.hpp"

#include <gtest/gtest.h>

#include "castor/robot/urdf_loader.hpp"

using namespace castor;
using namespace castor::robot;

namespace {
const char* kTwoLink = R"(<robot name="arm">
  <link name="base"><inertial><origin xyz="0.01 0 0.02"/><mass value="2.0"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0.1 0.05 -0.02" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="l1"><inertial><origin xyz="0 0 -0.15"/><mass value="0.3"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0005"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="l2"><inertial><origin xyz="0 0 -0.1"/><mass value="0.2"/>
    <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/></inertial></link>
</robot>)";
}  // namespace

TEST(Kinematics, PlanarChainMatchesClosedForm) {
  const RobotModel m = parseUrdf(kTwoLink, "two_link.urdf", ".");
  Eigen::VectorXd q(2);
  q << 0.4, -0.7;
  const std::vector<Pose> T = linkPoses(m, Pose::Identity(), q);
  // Rotations about +y tip -z towards -x: the tip of link 1 is at hip + 0.3 (-sin q1, 0, -cos q1).
  const Vec3 hip(0.1, 0.05, -0.02);
  const Vec3 knee = hip + 0.3 * Vec3(-std::sin(0.4), 0, -std::cos(0.4));
  EXPECT_TRUE(T[2].translation().isApprox(knee, 1e-12));
  const Vec3 l2_com = knee + 0.1 * Vec3(-std::sin(-0.3), 0, -std::cos(-0.3));
  EXPECT_TRUE((T[2] * Vec3(0, 0, -0.1)).isApprox(l2_com, 1e-12));
}

TEST(Kinematics, CompositeInertiaHasTotalMassAndCentreOfMass) {
  const RobotModel m = parseUrdf(kTwoLink, "two_link.urdf", ".");
  Eigen::VectorXd q(2);
  q << 0.2, 0.5;
  const Vec3 c = centreOfMass_root(m, q);
  const Mat6 M = compositeRigidBodyMatrix(m, q, c);
  EXPECT_NEAR(M(0, 0), 2.5, 1e-12);
  // About the centre of mass the coupling blocks vanish.
  EXPECT_LT((M.topRightCorner<3, 3>().norm()), 1e-12);
  // Parallel-axis theorem: about another point the rotational block grows by m (r.r - r r^T).
  const Vec3 p(0.03, -0.02, 0.05);
  const Mat6 Mp = compositeRigidBodyMatrix(m, q, p);
  const Vec3 r = c - p;
  const Mat3 shift = 2.5 * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  EXPECT_TRUE((Mp.bottomRightCorner<3, 3>().isApprox(M.bottomRightCorner<3, 3>() + shift, 1e-12)));
  EXPECT_TRUE(Mp.isApprox(Mp.transpose(), 1e-14));
}
