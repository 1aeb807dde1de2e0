// Tests plugin/src/dynamics/newton_euler.cpp (the theory's leg recursion, paper 3-1...3-28 for a
// general chain) against closed forms: the textbook planar two-link arm with point masses, static
// holding torques from the potential energy, and a link on a moving, rotating base.

#include <gtest/gtest.h>

#include <cmath>

#include "castor/dynamics/newton_euler.hpp"
#include "castor/robot/kinematics.hpp"

namespace castor {
namespace {

using robot::Pose;

robot::Link link(const std::string& name, double mass, const Vec3& com_L, const Mat3& inertia, int parent_joint) {
  robot::Link l;
  l.name = name;
  l.inertial.mass_kg = mass;
  l.inertial.com_L = com_L;
  l.inertial.inertia_com_L = inertia;
  l.parent_joint = parent_joint;
  return l;
}

robot::Joint joint(int parent, int child, const Pose& T_LpJ, const Vec3& axis) {
  robot::Joint j;
  j.name = "j" + std::to_string(child - 1);
  j.continuous = true;
  j.parent_link = parent;
  j.child_link = child;
  j.T_LpJ = T_LpJ;
  j.axis_J = axis.normalized();
  return j;
}

Pose translation(const Vec3& p) {
  Pose T = Pose::Identity();
  T.translation() = p;
  return T;
}

// Planar arm in the x-y plane, joints about z, point masses at the distal ends (Craig,
// Introduction to Robotics, 3rd ed., example 6.7).
robot::RobotModel planarArm(double m1, double l1, double m2, double l2) {
  robot::RobotModel m;
  m.links = {link("base", 1.0, Vec3::Zero(), Mat3::Identity(), -1), link("l1", m1, Vec3(l1, 0, 0), Mat3::Zero(), 0),
             link("l2", m2, Vec3(l2, 0, 0), Mat3::Zero(), 1)};
  m.joints = {joint(0, 1, Pose::Identity(), Vec3::UnitZ()), joint(1, 2, translation(Vec3(l1, 0, 0)), Vec3::UnitZ())};
  return m;
}

TEST(NewtonEuler, PlanarTwoLinkArmWithPointMassesMatchesTheTextbookClosedForm) {
  const double m1 = 1.7, l1 = 0.43, m2 = 0.9, l2 = 0.31, g = 9.81;
  const robot::RobotModel arm = planarArm(m1, l1, m2, l2);
  dynamics::NewtonEuler ne(arm);
  Eigen::VectorXd q(2), qd(2), qdd(2);
  q << 0.7, -1.1;
  qd << 1.3, -0.4;
  qdd << 2.1, 0.9;
  ne.inverseDynamics(dynamics::BaseMotion{}, q, qd, qdd, std::vector<Wrench>(3), Vec3(0, -g, 0));
  const double c1 = std::cos(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]), c12 = std::cos(q[0] + q[1]);
  // Craig eq. 6.60, gravity along -y.
  const double tau1 = m2 * l2 * l2 * (qdd[0] + qdd[1]) + m2 * l1 * l2 * c2 * (2 * qdd[0] + qdd[1]) +
                      (m1 + m2) * l1 * l1 * qdd[0] - m2 * l1 * l2 * s2 * qd[1] * qd[1] - 2 * m2 * l1 * l2 * s2 * qd[0] * qd[1] +
                      m2 * l2 * g * c12 + (m1 + m2) * l1 * g * c1;
  const double tau2 =
      m2 * l1 * l2 * c2 * qdd[0] + m2 * l1 * l2 * s2 * qd[0] * qd[0] + m2 * l2 * g * c12 + m2 * l2 * l2 * (qdd[0] + qdd[1]);
  const Eigen::VectorXd tau = ne.torques();
  EXPECT_NEAR(tau[0], tau1, 1e-12 * std::max(1.0, std::abs(tau1)));
  EXPECT_NEAR(tau[1], tau2, 1e-12 * std::max(1.0, std::abs(tau2)));
}

// A spatial three-link chain with skew axes, offset centres of mass and full inertia tensors.
robot::RobotModel spatialChain() {
  Mat3 I1, I2, I3;
  I1 << 0.012, 0.001, -0.002, 0.001, 0.009, 0.0005, -0.002, 0.0005, 0.007;
  I2 << 0.004, -0.0007, 0.0, -0.0007, 0.006, 0.0011, 0.0, 0.0011, 0.005;
  I3 << 0.002, 0.0003, 0.0002, 0.0003, 0.0015, -0.0001, 0.0002, -0.0001, 0.0025;
  Pose o2 = translation(Vec3(0.05, -0.02, -0.21));
  o2.linear() = Eigen::AngleAxisd(0.3, Vec3(1, 2, 0.5).normalized()).toRotationMatrix();
  Pose o3 = translation(Vec3(-0.03, 0.04, -0.18));
  robot::RobotModel m;
  m.links = {link("root", 2.0, Vec3::Zero(), Mat3::Identity() * 0.1, -1), link("a", 0.83, Vec3(0.02, 0.01, -0.11), I1, 0),
             link("b", 0.61, Vec3(-0.01, 0.03, -0.09), I2, 1), link("c", 0.29, Vec3(0.04, -0.01, -0.05), I3, 2)};
  m.joints = {joint(0, 1, translation(Vec3(-0.11, 0.09, -0.06)), Vec3(0.1, 1.0, 0.05)), joint(1, 2, o2, Vec3(1.0, 0.2, 0.0)),
              joint(2, 3, o3, Vec3(0.0, 0.3, 1.0))};
  return m;
}

double potentialEnergy(const robot::RobotModel& m, const Pose& T_W_root, const Eigen::VectorXd& q, const Vec3& g_W) {
  const std::vector<Pose> T = robot::linkPoses(m, T_W_root, q);
  double U = 0.0;
  for (std::size_t i = 1; i < m.links.size(); ++i) U -= m.links[i].inertial.mass_kg * g_W.dot(T[i] * m.links[i].inertial.com_L);
  return U;
}

TEST(NewtonEuler, StaticHoldingTorquesAreTheGradientOfThePotentialEnergy) {
  const robot::RobotModel m = spatialChain();
  dynamics::NewtonEuler ne(m);
  dynamics::BaseMotion base;
  base.T_W_root.linear() = Eigen::AngleAxisd(0.4, Vec3(0.3, -0.5, 1.0).normalized()).toRotationMatrix();
  base.T_W_root.translation() = Vec3(1.2, -0.7, 0.3);
  const Vec3 g_W(0.3, -1.2, -9.7);
  Eigen::VectorXd q(3), zero = Eigen::VectorXd::Zero(3);
  q << 0.61, -0.93, 1.37;
  ne.inverseDynamics(base, q, zero, zero, std::vector<Wrench>(4), g_W);
  // Holding torque tau = dU/dq (virtual work), by central differences of the potential energy.
  const double h = 1e-6;
  for (Eigen::Index j = 0; j < 3; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    const double dU = (potentialEnergy(m, base.T_W_root, qp, g_W) - potentialEnergy(m, base.T_W_root, qm, g_W)) / (2 * h);
    EXPECT_NEAR(ne.torques()[j], dU, 1e-7 * std::max(1.0, std::abs(dU))) << "joint " << j;
  }
  // The legs' wrench on the root holds up their weight: force = total limb weight.
  const double m_limbs = 0.83 + 0.61 + 0.29;
  EXPECT_LT((ne.wrenchOnRootFromChildren().force_N - m_limbs * g_W).norm(), 1e-12 * m_limbs * g_W.norm());
}

TEST(NewtonEuler, PointMassOnATranslatingRotatingBaseMatchesTheClosedForm) {
  // Base rotating at constant rate Omega about z through its origin and translating at constant
  // velocity V; a joint about z at distance d along the base's x carries a point mass at l. With
  // theta = Omega t + q the torque is tau = m l^2 q'' + m l d Omega^2 sin q (a constant V and
  // gravity along the axis add nothing; q' gives a purely radial acceleration).
  const double m = 0.73, l = 0.27, d = 0.41, Omega = 1.9, psi = 0.6;
  robot::RobotModel model;
  model.links = {link("base", 3.0, Vec3::Zero(), Mat3::Identity(), -1), link("arm", m, Vec3(l, 0, 0), Mat3::Zero(), 0)};
  model.joints = {joint(0, 1, translation(Vec3(d, 0, 0)), Vec3::UnitZ())};
  dynamics::NewtonEuler ne(model);
  dynamics::BaseMotion base;
  base.T_W_root.linear() = Eigen::AngleAxisd(psi, Vec3::UnitZ()).toRotationMatrix();
  base.T_W_root.translation() = Vec3(0.5, 2.0, -1.0);
  base.v_W = Vec3(0.3, -0.2, 0.1);
  base.omega_W = Vec3(0, 0, Omega);
  Eigen::VectorXd q(1), qd(1), qdd(1);
  for (double qv : {0.0, 0.8, -2.3}) {
    q << qv;
    qd << 1.7;
    qdd << -3.1;
    ne.inverseDynamics(base, q, qd, qdd, std::vector<Wrench>(2), Vec3(0, 0, -9.81));
    const double expected = m * l * l * qdd[0] + m * l * d * Omega * Omega * std::sin(qv);
    EXPECT_NEAR(ne.torques()[0], expected, 1e-12 * std::max(1.0, std::abs(expected))) << "q = " << qv;
  }
}

TEST(NewtonEuler, BaseAccelerationActsLikeReversedGravity) {
  // Einstein's elevator: a base accelerating at a with no gravity loads the chain as gravity -a.
  const robot::RobotModel m = spatialChain();
  dynamics::NewtonEuler ne(m);
  Eigen::VectorXd q(3), qd(3), qdd(3);
  q << -0.2, 0.7, 0.4;
  qd << 0.9, -1.4, 0.6;
  qdd << 2.2, 1.1, -0.8;
  dynamics::BaseMotion base;
  base.a_W = Vec3(1.3, -0.6, 2.4);
  ne.inverseDynamics(base, q, qd, qdd, std::vector<Wrench>(4), Vec3::Zero());
  const Eigen::VectorXd tau_accel = ne.torques();
  ne.inverseDynamics(dynamics::BaseMotion{}, q, qd, qdd, std::vector<Wrench>(4), -base.a_W);
  EXPECT_LT((tau_accel - ne.torques()).norm(), 1e-12 * std::max(1.0, tau_accel.norm()));
}

// The entry point for callers that have the link states (the joint drive) against the one that
// computes them from q: same torques and accelerations, here on an accelerating, turning base with
// external wrenches. (tests/reference checks it on Bullet's link states.)
TEST(NewtonEuler, GivenLinkMotionGivesTheTorquesOfTheJointPositions) {
  const robot::RobotModel m = spatialChain();
  Eigen::VectorXd q(3), qd(3), qdd(3);
  q << 0.5, -0.9, 1.2;
  qd << -1.1, 0.7, 1.6;
  qdd << 0.4, -2.5, 1.9;
  dynamics::BaseMotion base;
  base.T_W_root.linear() = Eigen::AngleAxisd(0.7, Vec3(0.3, -1.0, 0.4).normalized()).toRotationMatrix();
  base.T_W_root.translation() = Vec3(0.4, -1.2, 0.8);
  base.v_W = Vec3(0.25, 0.1, -0.3);
  base.omega_W = Vec3(0.6, -0.2, 0.9);
  base.a_W = Vec3(-0.7, 1.1, 0.3);
  base.alpha_W = Vec3(0.5, 0.8, -1.3);
  std::vector<Wrench> ext(4);
  for (std::size_t i = 0; i < ext.size(); ++i) {
    ext[i].force_N = Vec3(0.2, -0.1 * static_cast<double>(i), 0.3);
    ext[i].moment_Nm = Vec3(-0.01 * static_cast<double>(i), 0.02, 0.005);
  }
  const Vec3 g(0.3, -0.1, -9.81);
  dynamics::NewtonEuler from_q(m);
  from_q.inverseDynamics(base, q, qd, qdd, ext, g);
  std::vector<dynamics::LinkMotion> motion(4);
  for (std::size_t i = 0; i < 4; ++i) {
    const dynamics::LinkKinematics& k = from_q.links()[i];
    motion[i] = {k.T_WL.linear(), k.p_com_W, k.v_com_W, k.omega_W};
  }
  dynamics::NewtonEuler from_motion(m);
  from_motion.inverseDynamics(motion, qd, qdd, base.a_W, base.alpha_W, ext, g);
  const Eigen::VectorXd tau = from_q.torques();
  EXPECT_GT(tau.cwiseAbs().minCoeff(), 1e-3);
  EXPECT_LT((from_motion.torques() - tau).cwiseAbs().maxCoeff(), 1e-13 * tau.cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(from_motion.links()[i].a_com_W.isApprox(from_q.links()[i].a_com_W, 1e-13)) << i;
    EXPECT_TRUE(from_motion.links()[i].T_WL.isApprox(from_q.links()[i].T_WL, 1e-13)) << i;
  }
  const Wrench w_q = from_q.wrenchOnRootFromChildren(), w_m = from_motion.wrenchOnRootFromChildren();
  EXPECT_TRUE(w_m.force_N.isApprox(w_q.force_N, 1e-13) && w_m.moment_Nm.isApprox(w_q.moment_Nm, 1e-13));
}

}  // namespace
}  // namespace castor
