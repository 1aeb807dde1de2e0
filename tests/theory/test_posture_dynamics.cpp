// Tests plugin/src/theory/posture_dynamics.cpp: the algebraic loop between the hip wrench and the
// body's acceleration is closed exactly (the body's Newton-Euler equation holds with the hip
// wrench recomputed at the solved acceleration), a free robot conserves momentum while it paddles,
// and the paper's M_RB options are the paper's matrices.

#include <gtest/gtest.h>

#include "castor/core/euler.hpp"
#include "castor/robot/kinematics.hpp"
#include "castor/theory/external_loads.hpp"
#include "castor/theory/paper_mass_matrix.hpp"
#include "castor/theory/posture_dynamics.hpp"
#include "castor/theory/theory_simulation.hpp"
#include "test_scenes.hpp"

namespace castor {
namespace {

using TS = scene::TheorySpec;

theory::BodyState generalState() {
  theory::BodyState x;
  x.p_WBo = Vec3(0.7, -0.4, 1.1);
  x.rpy_rad = Vec3(0.12, -0.21, 0.83);
  x.v_B = Vec3(0.31, -0.06, 0.11);
  x.omega_B = Vec3(0.23, -0.34, 0.17);
  return x;
}

TEST(PostureDynamics, BodyEquationHoldsWithTheHipWrenchAtTheSolvedAcceleration) {
  // Full fidelity, every force law on, a current that accelerates, and a body centre of mass off
  // the frame origin so the transport terms are exercised.
  scene::Scene sc = test::paperScene("alternate.toml", {{"fluid.current", "[0.05, -0.03, 0.02]"},
                                                        {"fluid.current_gust.amplitude", "[0.02, 0.01, 0.0]"},
                                                        {"fluid.current_gust.frequency", "0.7"},
                                                        {"body.tow_force", "[0.4, 0.1, -0.2]"},
                                                        {"body.centre_of_pressure", "[0.03, 0.0, 0.01]"}});
  sc.robot.links[0].inertial.com_L = Vec3(0.004, -0.002, 0.006);
  const gait::Gait gait = sc.makeGait();
  theory::PostureDynamics dyn(sc, sc.theory, gait);
  const double t = 1.37;
  const theory::BodyState x = generalState();
  theory::LegOutputs legs;
  const theory::Rates rates = dyn.evaluate(t, x, &legs);

  const Mat3 R = rotationFromEuler({x.rpy_rad.x(), x.rpy_rad.y(), x.rpy_rad.z()});
  const robot::Inertial& body = sc.robot.links[0].inertial;
  const Vec3 c_W = R * body.com_L, omega_W = R * x.omega_B;
  const Vec3 a_O = rates.accel_W.head<3>(), alpha = rates.accel_W.tail<3>();
  const Vec3 a_com = a_O + alpha.cross(c_W) + omega_W.cross(omega_W.cross(c_W));
  const Mat3 M_At = R * Mat3(sc.body.added_mass.head<3>().asDiagonal()) * R.transpose();
  const Mat3 I_W = R * (body.inertia_com_L + Mat3(sc.body.added_mass.tail<3>().asDiagonal())) * R.transpose();
  const theory::ExternalLoads loads(sc, sc.theory, gait, dyn.model());
  const theory::ExternalLoads::BodyLoad load = loads.bodyLoad(t, R, x.p_WBo + c_W, R * x.v_B + omega_W.cross(c_W), omega_W);
  const Vec3 F_hip = R * legs.hips_on_body_B.force_N, M_hip = R * legs.hips_on_body_B.moment_Nm;
  // m a_com + M_A a_com = F; I alpha + w x I w = M (about the centre of mass).
  const Vec3 force_residual = body.mass_kg * a_com + M_At * a_com - load.wrench_W.force_N - F_hip;
  const Vec3 moment_residual = I_W * alpha + omega_W.cross(I_W * omega_W) - load.wrench_W.moment_Nm - M_hip;
  const double F_scale = std::max(1.0, F_hip.norm()), M_scale = std::max(1.0, M_hip.norm());
  EXPECT_LT(force_residual.norm(), 1e-10 * F_scale) << "hip force " << F_hip.transpose();
  EXPECT_LT(moment_residual.norm(), 1e-10 * M_scale) << "hip moment " << M_hip.transpose();
  // Body-frame rates from the world-frame acceleration: v_B' = R^T a_O - w x v.
  EXPECT_LT((rates.nu_dot_B.head<3>() - (R.transpose() * a_O - x.omega_B.cross(x.v_B))).norm(), 1e-12);
}

// Whole-robot centre of mass and angular momentum about it, world frame, from the theory's state
// and the gait (the legs' motion), by the outward Newton-Euler pass.
struct RobotMomentum {
  Vec3 com_W = Vec3::Zero();
  Vec3 P_W = Vec3::Zero();
  Vec3 H_com_W = Vec3::Zero();
};

RobotMomentum momentum(const robot::RobotModel& m, const gait::Gait& gait, double t, const theory::BodyState& x) {
  const auto n = static_cast<Eigen::Index>(m.numJoints());
  Eigen::VectorXd q(n), qd(n), qdd = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const gait::JointTarget d = gait.joint(static_cast<std::size_t>(j), t);
    q[j] = d.q_rad;
    qd[j] = d.qd_radps;
  }
  dynamics::BaseMotion base;
  const Mat3 R = rotationFromEuler({x.rpy_rad.x(), x.rpy_rad.y(), x.rpy_rad.z()});
  base.T_W_root.linear() = R;
  base.T_W_root.translation() = x.p_WBo;
  base.v_W = R * x.v_B;
  base.omega_W = R * x.omega_B;
  dynamics::NewtonEuler ne(m);
  ne.kinematics(base, q, qd, qdd);
  RobotMomentum out;
  double mass = 0.0;
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    out.com_W += m.links[i].inertial.mass_kg * ne.links()[i].p_com_W;
    mass += m.links[i].inertial.mass_kg;
  }
  out.com_W /= mass;
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    const dynamics::LinkKinematics& k = ne.links()[i];
    const Mat3 I_W = k.T_WL.linear() * m.links[i].inertial.inertia_com_L * k.T_WL.linear().transpose();
    out.P_W += m.links[i].inertial.mass_kg * k.v_com_W;
    out.H_com_W += (k.p_com_W - out.com_W).cross(m.links[i].inertial.mass_kg * k.v_com_W) + I_W * k.omega_W;
  }
  return out;
}

struct Drift {
  double com_m = 0.0, momentum = 0.0, angular_momentum = 0.0;
};

Drift paddleInVacuum(const TS& spec, double duration_s) {
  // No gravity, no fluid: nothing outside the robot acts on it.
  const scene::Scene sc =
      test::paperScene("alternate.toml", test::concat(test::fluidOff(), {{"simulation.gravity", "[0.0, 0.0, 0.0]"},
                                                                         {"simulation.duration", std::to_string(duration_s)},
                                                                         {"analysis.settle_time", "0.5"}}));
  theory::TheorySimulation th(sc, spec);
  const gait::Gait gait = sc.makeGait();
  const RobotMomentum m0 = momentum(th.model(), gait, 0.0, th.state());
  Drift d;
  for (std::size_t k = 0; k < sc.numSteps(); ++k) {
    th.step();
    const RobotMomentum m = momentum(th.model(), gait, th.time(), th.state());
    d.com_m = std::max(d.com_m, (m.com_W - m0.com_W).norm());
    d.momentum = std::max(d.momentum, m.P_W.norm());
    d.angular_momentum = std::max(d.angular_momentum, m.H_com_W.norm());
  }
  return d;
}

TEST(PostureDynamics, FreeRobotPaddlingInVacuumKeepsItsCentreOfMassAndZeroMomentum) {
  const Drift d = paddleInVacuum(TS{}, 1.5);
  // Scale: the legs swing their 0.66 kg over ~0.2 m at ~1 m/s, so momenta of order 0.1 to 1.
  EXPECT_LT(d.com_m, 1e-9);
  EXPECT_LT(d.momentum, 1e-9);
  EXPECT_LT(d.angular_momentum, 1e-9);
  // The paper's constant diagonal M_RB does not couple the legs' inertia to the body, and this
  // test sees it: the centre of mass wanders by orders of magnitude more.
  TS paper;
  paper.mass_matrix = TS::MassMatrix::paper_diagonal;
  EXPECT_GT(paddleInVacuum(paper, 1.5).com_m, 1e-4);
}

TEST(PostureDynamics, PaperMassMatricesAreThePapers) {
  const Mat6 full = theory::paperMassMatrixFull(), diag = theory::paperMassMatrixDiagonal();
  Vec6 d;
  d << 4.35, 4.35, 4.35, 0.21, 0.28, 0.32;
  EXPECT_EQ(diag, Mat6(d.asDiagonal()));
  EXPECT_EQ(full.diagonal(), d);
  EXPECT_EQ(full(3, 5), 0.0015);  // (3-31) as printed, not symmetric
  EXPECT_EQ(full(5, 3), 0.0019);
  EXPECT_EQ((full - diag).cwiseAbs().sum(), 0.0015 + 0.0019);

  // The option puts it, plus the added mass, in world axes about the body origin.
  // Without the trim ballast, whose point mass moves the body's centre off its frame's origin.
  const scene::Scene sc = test::paperScene("alternate.toml", {{"ballast.mass", "0"}});
  const gait::Gait gait = sc.makeGait();
  TS spec;
  spec.mass_matrix = TS::MassMatrix::paper_diagonal;
  const theory::PostureDynamics dyn(sc, spec, gait);
  const Mat3 R = rotationFromEuler({0.2, -0.3, 1.1});
  Mat6 T = Mat6::Zero();
  T.topLeftCorner<3, 3>() = R;
  T.bottomRightCorner<3, 3>() = R;
  const Mat6 expected = T * Mat6((d + sc.body.added_mass).asDiagonal()) * T.transpose();
  EXPECT_LT((dyn.massMatrix_W(R, Eigen::VectorXd::Zero(10)) - expected).norm(), 1e-14);
}

TEST(PostureDynamics, UrdfMassMatrixIsTheCompositeInertiaAtTheCurrentJointAngles) {
  scene::Scene sc = test::paperScene("alternate.toml", {{"hydro.added_mass", "false"}});
  const gait::Gait gait = sc.makeGait();
  const theory::PostureDynamics dyn(sc, sc.theory, gait);
  Eigen::VectorXd q(10);
  q << 0.3, -0.2, 0.5, 0.1, 0.7, -0.4, 0.2, 0.6, -0.3, 0.45;
  const Mat6 crb = robot::compositeRigidBodyMatrix(sc.robot, q, Vec3::Zero());
  EXPECT_LT((dyn.massMatrix_W(Mat3::Identity(), q) - crb).norm(), 1e-14);
  EXPECT_NEAR(crb(0, 0), sc.robot.totalMass_kg(), 1e-12);
}

}  // namespace
}  // namespace castor
