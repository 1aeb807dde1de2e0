// Tests plugin/src/cfd/web_trajectory.cpp and rigid_motion.cpp: the web's pose along the gait
// against the closed form of the shipped hind leg (a planar chain of three joints about body y),
// the motion table against the poses it must carry the mesh to, and the XYZ angles' round trip.
#include "castor/cfd/web_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "castor/cfd/rigid_motion.hpp"
#include "castor/scene/scene_loader.hpp"

using namespace castor;
using namespace castor::cfd;

namespace {

const scene::Scene& alternate() {
  static const scene::Scene sc = scene::loadScene(CASTOR_SOURCE_DIR "/scenes/alternate.toml");
  return sc;
}

// The joint whose child link is `link`.
const robot::Joint& parentJoint(const robot::RobotModel& m, int link) {
  for (const robot::Joint& j : m.joints)
    if (j.child_link == link) return j;
  throw std::runtime_error("no joint");
}

}  // namespace

// hip, knee and ankle turn about body y; each joint's origin is a pure offset in its parent's
// frame. So the web centre is p = o_hip + Ry(q1) (o_knee + Ry(q2) (o_ankle + Ry(q3) c)) and the
// web's axes are Ry(q1 + q2 + q3) times their axes in the foot frame, written out here.
TEST(WebTrajectory, FollowsTheClosedFormOfThePlanarHindLegAlongTheGait) {
  const scene::Scene& sc = alternate();
  const gait::Gait gait = sc.makeGait();
  ASSERT_EQ(sc.feet.size(), 2u);
  for (std::size_t foot = 0; foot < 2; ++foot) {
    const scene::FootSpec& f = sc.feet[foot];
    const robot::Joint& ankle = parentJoint(sc.robot, f.link);
    const robot::Joint& knee = parentJoint(sc.robot, ankle.parent_link);
    const robot::Joint& hip = parentJoint(sc.robot, knee.parent_link);
    ASSERT_EQ(hip.parent_link, 0);  // on the body
    for (const robot::Joint* j : {&hip, &knee, &ankle}) {
      ASSERT_TRUE(j->axis_J.isApprox(Vec3::UnitY())) << j->name;
      ASSERT_TRUE(j->T_LpJ.linear().isIdentity(1e-15)) << j->name;
    }
    const auto index = [&](const robot::Joint& j) { return static_cast<std::size_t>(j.child_link - 1); };
    const double T = 1.0 / sc.gait.frequency_hz;
    const std::vector<WebPose> traj = webTrajectory(sc, foot, 2.0 * T, T, 70);
    ASSERT_EQ(traj.size(), 72u);  // 70 steps, the end, one past it
    for (std::size_t k = 0; k < traj.size(); k += 9) {
      const double t = traj[k].t_s;
      EXPECT_NEAR(t, 2.0 * T + static_cast<double>(k) * T / 70.0, 1e-12);
      const double q1 = gait.joint(index(hip), t).q_rad, q2 = gait.joint(index(knee), t).q_rad,
                   q3 = gait.joint(index(ankle), t).q_rad;
      const auto Ry = [](double q) { return Eigen::AngleAxisd(q, Vec3::UnitY()).toRotationMatrix(); };
      const Vec3 p = hip.T_LpJ.translation() +
                     Ry(q1) * (knee.T_LpJ.translation() + Ry(q2) * (ankle.T_LpJ.translation() + Ry(q3) * f.geometry.centre_L));
      EXPECT_LT((traj[k].p_BFo_m - p).norm(), 1e-12) << "foot " << foot << " t " << t;
      const Mat3 R = Ry(q1 + q2 + q3);
      EXPECT_LT((traj[k].R_BF.col(0) - R * f.geometry.normal_L).norm(), 1e-12);
      EXPECT_LT((traj[k].R_BF.col(2) - R * f.geometry.axis_L).norm(), 1e-12);
      EXPECT_TRUE((traj[k].R_BF.transpose() * traj[k].R_BF).isIdentity(1e-12));
      EXPECT_NEAR(traj[k].R_BF.determinant(), 1.0, 1e-12);
      EXPECT_NEAR(traj[k].area_m2, gait::webArea(f.area_contracted_m2, f.area_extended_m2, gait.webExtension(f.leg, t)), 1e-15);
    }
  }
  // The gait moves the web through a stroke: tens of millimetres and tens of degrees.
  const std::vector<WebPose> traj = webTrajectory(sc, 0, 2.0, 1.0, 100);
  double reach = 0.0, turn = 0.0;
  for (const WebPose& w : traj) {
    reach = std::max(reach, (w.p_BFo_m - traj.front().p_BFo_m).norm());
    turn = std::max(turn, Eigen::AngleAxisd(w.R_BF * traj.front().R_BF.transpose()).angle());
  }
  EXPECT_GT(reach, 0.05);
  EXPECT_GT(turn, 0.3);
}

TEST(WebTrajectory, TheMotionTableCarriesTheFirstPoseToEveryOther) {
  const scene::Scene& sc = alternate();
  const std::vector<WebPose> traj = webTrajectory(sc, 1, 2.3, 1.0, 40);
  const std::vector<MotionSample> table = webMotionTable(traj);
  ASSERT_EQ(table.size(), traj.size());
  EXPECT_EQ(table.front().t_s, 0.0);
  const Vec3 c = traj.front().p_BFo_m;
  // Points of the web in its first pose: its centre and a corner 30 mm and 40 mm off it.
  const Vec3 corner0 = c + traj.front().R_BF * Vec3(0.0, 0.03, 0.04);
  for (std::size_t k = 0; k < traj.size(); ++k) {
    const Mat3 R = rotationXyz(table[k].angles_xyz_deg);
    const auto move = [&](const Vec3& p0) { return Vec3(R * (p0 - c) + c + table[k].translation_m); };
    EXPECT_NEAR(table[k].t_s, traj[k].t_s - traj.front().t_s, 1e-12);
    EXPECT_LT((move(c) - traj[k].p_BFo_m).norm(), 1e-12);
    EXPECT_LT((move(corner0) - (traj[k].p_BFo_m + traj[k].R_BF * Vec3(0.0, 0.03, 0.04))).norm(), 1e-12);
    if (k > 0) EXPECT_LT((table[k].angles_xyz_deg - table[k - 1].angles_xyz_deg).cwiseAbs().maxCoeff(), 10.0);
  }
  EXPECT_THROW(webTrajectory(sc, 2, 0.0, 1.0, 40), std::invalid_argument);
  EXPECT_THROW(webTrajectory(sc, 0, 0.0, 1.0, 0), std::invalid_argument);
}

TEST(RigidMotion, XyzAnglesRoundTripAndStayContinuousThroughAHalfTurn) {
  for (const Vec3& a : {Vec3(12.0, -37.0, 71.0), Vec3(-170.0, 5.0, 160.0), Vec3(0.3, 89.0, -2.0), Vec3(45.0, -90.0, 0.0)}) {
    const Mat3 R = rotationXyz(a);
    EXPECT_LT((rotationXyz(anglesXyz_deg(R)) - R).norm(), 1e-9) << a.transpose();
  }
  // Rx(a) Ry(b) Rz(c) is z first about the fixed axes: Rz alone turns x into y.
  EXPECT_LT((rotationXyz(Vec3(0, 0, 90)) * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
  EXPECT_LT((rotationXyz(Vec3(90, 0, 90)) * Vec3::UnitX() - Vec3::UnitZ()).norm(), 1e-15);
  // A turn about x through 360 degrees in steps of 20: the table's angle grows steadily.
  Vec3 previous = Vec3::Zero();
  for (int k = 0; k <= 18; ++k) {
    const Mat3 R = Eigen::AngleAxisd(20.0 * k * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix();
    const MotionSample s = motionBetween(0.1 * k, Vec3(1, 2, 3), Mat3::Identity(), Vec3(1, 2, 3), R, previous);
    EXPECT_NEAR(s.angles_xyz_deg.x(), 20.0 * k, 1e-9);
    previous = s.angles_xyz_deg;
  }
  const std::string text = tabulated6DoFText({{0.0, Vec3::Zero(), Vec3::Zero()}, {0.5, Vec3(0.1, 0, 0), Vec3(0, 0, 3)}});
  EXPECT_EQ(text, "2\n(\n(0 ((0 0 0) (0 0 0)))\n(0.5 ((0.1 0 0) (0 0 3)))\n)\n");
}

// The velocities and accelerations of the outward pass against central differences of the poses.
TEST(WebTrajectory, VelocitiesAndAccelerationsAreTheRatesOfThePoses) {
  const scene::Scene& sc = alternate();
  const double h = 1e-5;
  for (double t : {2.05, 2.37, 2.81}) {
    const WebPose w = webPoseAt(sc, 0, t), before = webPoseAt(sc, 0, t - h), after = webPoseAt(sc, 0, t + h);
    const Vec3 v = (after.p_BFo_m - before.p_BFo_m) / (2 * h);
    const Vec3 a = (after.p_BFo_m - 2.0 * w.p_BFo_m + before.p_BFo_m) / (h * h);
    EXPECT_LT((w.v_BFo_mps - v).norm(), 1e-7 * (1.0 + v.norm())) << t;
    EXPECT_LT((w.a_BFo_mps2 - a).norm(), 1e-3 * (1.0 + a.norm())) << t;
    // The normal turns at omega x n.
    const Vec3 ndot = (after.R_BF.col(0) - before.R_BF.col(0)) / (2 * h);
    EXPECT_LT((w.omega_radps.cross(w.R_BF.col(0)) - ndot).norm(), 1e-7 * (1.0 + ndot.norm())) << t;
    EXPECT_NEAR(w.area_rate_m2ps, (after.area_m2 - before.area_m2) / (2 * h), 1e-6 * (1.0 + std::abs(w.area_rate_m2ps)));
    EXPECT_LT((w.foot_link.v_W - (after.foot_link.p_WLo - before.foot_link.p_WLo) / (2 * h)).norm(), 1e-7);
  }
}
