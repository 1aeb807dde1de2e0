// Tests plugin/src/theory/theory_simulation.cpp against the reference (plugin/src/reference/):
// with the body held (fixed base) both see the same leg motion, so the joint torques and the
// legs' wrench on the body must agree, with the fluid off and then on.
//
// The reference's hip wrench is not read from Bullet (it does not report joint reactions) but
// from the momentum balance of the limbs, an independent route: with the body fixed,
//   W_legs_on_body = sum of the external loads on the limbs (fluid, gravity) - (dP/dt, dH_O/dt),
// P and H_O the limbs' linear momentum and angular momentum about the body's centre of mass O,
// differenced over each Bullet step.
//
// Tolerance, from how the reference drives its joints (reference/joint_drive.hpp): its torque is
// RNEA(q, qd, qdd_gait + a_pd; loads(q, qd)), the theory's RNEA(q_gait, qd_gait, qdd_gait;
// loads(q_gait, qd_gait)). They differ by
//   (1) the PD share, RNEA's part linear in a_pd = w^2 (q_gait - q) + 2 zeta w (qd_gait - qd),
//       computed here at every step from the reference's actual joint state;
//   (2) the response to the joint velocity error: semi-implicit Euler leaves Bullet's joint
//       velocities about half a step behind the positions, qd - qd_gait ~ -qdd dt / 2 (measured:
//       0.013 rad/s at the ankles), which moves the velocity-product terms and, with the fluid
//       on, the foot's v|v| law; it is estimated as the theory's own change for that lag, with a
//       factor 2 for the PD's redistribution of it;
//   (3) for the hip wrench, the momentum difference approximates the derivative half a step late:
//       (dt / 2) |dW/dt|, from the theory's hip-wrench series.
// Each tolerance is also checked to stay under 2 % of the quantity's scale, so the test can fail.

#include <gtest/gtest.h>

#include "castor/reference/water.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/theory/external_loads.hpp"
#include "castor/theory/posture_dynamics.hpp"
#include "castor/theory/theory_simulation.hpp"
#include "test_scenes.hpp"

namespace castor {
namespace {

struct Momentum {
  Vec3 P = Vec3::Zero();
  Vec3 H_O = Vec3::Zero();
};

Momentum limbMomentum(const scene::Scene& sc, reference::BulletRobot& robot, const std::vector<reference::LinkState>& s,
                      const Vec3& O) {
  Momentum m;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const robot::Inertial& in = sc.robot.links[i].inertial;
    const Mat3 R_WL = s[i].R_WP * robot.T_LP(static_cast<int>(i)).linear().transpose();
    const Mat3 I_W = R_WL * in.inertia_com_L * R_WL.transpose();
    m.P += in.mass_kg * s[i].v_W;
    m.H_O += (s[i].p_WPo - O).cross(in.mass_kg * s[i].v_W) + I_W * s[i].omega_W;
  }
  return m;
}

Vec6 stack(const Wrench& w) {
  Vec6 v;
  v << w.force_N, w.moment_Nm;
  return v;
}

struct Agreement {
  Eigen::VectorXd torque_error, torque_tolerance, torque_scale;  // maxima over the run, N m
  Vec6 wrench_error = Vec6::Zero(), wrench_tolerance = Vec6::Zero(), wrench_scale = Vec6::Zero();
};

Agreement runFixedBase(const scene::Scene& sc) {
  reference::ReferenceSimulation ref(sc);
  theory::TheorySimulation th(sc);
  const gait::Gait gait = sc.makeGait();
  const theory::ExternalLoads loads(sc, sc.theory, gait, sc.robot);
  dynamics::NewtonEuler ne(sc.robot);
  const auto n = static_cast<Eigen::Index>(sc.robot.numJoints());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const std::vector<Wrench> no_loads(sc.robot.links.size());
  const double w = 2.0 * M_PI * sc.drive.bandwidth_hz, zeta = sc.drive.damping_ratio, dt = sc.dt_s;

  Agreement a;
  a.torque_error = a.torque_tolerance = a.torque_scale = zero;
  Eigen::VectorXd pd_max = zero, lag_max = zero;
  Vec6 pd_w_max = Vec6::Zero(), lag_w_max = Vec6::Zero(), rate_w_max = Vec6::Zero(), previous = Vec6::Zero();
  Eigen::VectorXd q(n), a_pd(n), qg(n), qdg(n), qddg(n);
  std::vector<Wrench> ext;
  std::vector<reference::LinkState> s0, s1;
  const auto steps = sc.numSteps();
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = ref.time();
    const theory::LegOutputs legs = th.legsNow();
    const Vec6 W_th = stack(legs.hips_on_body_B);  // body axes = world axes at the identity pose
    for (Eigen::Index j = 0; j < n; ++j) {
      const gait::JointTarget d = gait.joint(static_cast<std::size_t>(j), t);
      qg[j] = d.q_rad;
      qdg[j] = d.qd_radps;
      qddg[j] = d.qdd_radps2;
      q[j] = ref.robot().jointPosition(static_cast<int>(j));
      a_pd[j] = w * w * (d.q_rad - q[j]) + 2.0 * zeta * w * (d.qd_radps - ref.robot().jointVelocity(static_cast<int>(j)));
    }
    // (1) PD share.
    ne.inverseDynamics(dynamics::BaseMotion{}, q, zero, a_pd, no_loads, Vec3::Zero());
    pd_max = pd_max.cwiseMax(ne.torques().cwiseAbs());
    pd_w_max = pd_w_max.cwiseMax(stack(ne.wrenchOnRootFromChildren()).cwiseAbs());
    // (2) the theory's response to the integrator's half-step velocity lag.
    const Eigen::VectorXd qd_lag = qdg - 0.5 * dt * qddg;
    ne.kinematics(dynamics::BaseMotion{}, qg, qd_lag, qddg);
    loads.limbLoads(t, ne.links(), ext);
    ne.inverseDynamics(dynamics::BaseMotion{}, qg, qd_lag, qddg, ext, loads.gravity_W());
    lag_max = lag_max.cwiseMax((ne.torques() - legs.torque_Nm).cwiseAbs());
    lag_w_max = lag_w_max.cwiseMax((stack(ne.wrenchOnRootFromChildren()) - W_th).cwiseAbs());
    // (3) rate of the hip wrench.
    if (k > 0) rate_w_max = rate_w_max.cwiseMax((W_th - previous).cwiseAbs() / dt);
    previous = W_th;

    ref.robot().linkStates(s0);
    ref.step();
    th.step();
    ref.robot().linkStates(s1);
    a.torque_error = a.torque_error.cwiseMax((ref.jointTorques() - legs.torque_Nm).cwiseAbs());
    a.torque_scale = a.torque_scale.cwiseMax(legs.torque_Nm.cwiseAbs());

    const Vec3 O = s0[0].p_WPo;
    const Momentum m0 = limbMomentum(sc, ref.robot(), s0, O), m1 = limbMomentum(sc, ref.robot(), s1, O);
    const std::vector<Wrench>& applied = ref.water().wrenches_W();  // computed at the step's start
    Wrench on_body;
    for (std::size_t i = 1; i < s0.size(); ++i) {
      const Vec3 f = applied[i].force_N + sc.robot.links[i].inertial.mass_kg * sc.gravity_W;
      on_body.force_N += f;
      on_body.moment_Nm += applied[i].moment_Nm + (s0[i].p_WPo - O).cross(f);
    }
    on_body.force_N -= (m1.P - m0.P) / dt;
    on_body.moment_Nm -= (m1.H_O - m0.H_O) / dt;
    a.wrench_error = a.wrench_error.cwiseMax((stack(on_body) - W_th).cwiseAbs());
    a.wrench_scale = a.wrench_scale.cwiseMax(W_th.cwiseAbs());
  }
  a.torque_tolerance = pd_max + 2.0 * lag_max + 1e-6 * a.torque_scale;
  a.wrench_tolerance = pd_w_max + 2.0 * lag_w_max + 0.5 * dt * rate_w_max + 1e-6 * a.wrench_scale +
                       Vec6::Constant(1e-12);  // round-off floor for components that are zero by symmetry
  return a;
}

void expectAgreement(const scene::Scene& sc, const Agreement& a) {
  for (Eigen::Index j = 0; j < a.torque_error.size(); ++j) {
    const std::string& name = sc.robot.joints[static_cast<std::size_t>(j)].name;
    EXPECT_LE(a.torque_error[j], a.torque_tolerance[j]) << name << ": torque scale " << a.torque_scale[j] << " N m";
    // The tolerance must stay small against the torque itself, or the test could not fail.
    EXPECT_LE(a.torque_tolerance[j], 0.02 * a.torque_scale[j]) << name;
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_LE(a.wrench_error[i], a.wrench_tolerance[i]) << "hip wrench component " << i;
    EXPECT_LE(a.wrench_tolerance[i], 0.02 * a.wrench_scale.segment<3>(i < 3 ? 0 : 3).maxCoeff()) << "component " << i;
  }
}

TEST(TheoryVsReference, FixedBaseFluidOffTorquesAndHipWrenchAgree) {
  const scene::Scene sc = test::paperScene("alternate.toml", test::concat(test::fluidOff(), {{"robot.fixed_base", "true"},
                                                                                             {"simulation.duration", "2.0"},
                                                                                             {"analysis.settle_time", "1.0"}}));
  expectAgreement(sc, runFixedBase(sc));
}

TEST(TheoryVsReference, FixedBaseFluidOnTorquesAndHipWrenchAgree) {
  // Without the trim ballast: its tolerances scale with components that are exactly zero then.
  // At a quarter of the shipped step: the reference's first-order lag (tolerance terms (2) and (3))
  // grows with the webs' added-mass rate, which switches on within 50 ms, and at 1 ms it would be
  // 4 % of the hip wrench, too loose for the test to mean anything.
  const scene::Scene sc = test::paperScene("alternate.toml", {{"robot.fixed_base", "true"},
                                                              {"simulation.dt", "0.00025"},
                                                              {"simulation.duration", "2.0"},
                                                              {"analysis.settle_time", "1.0"},
                                                              {"ballast.mass", "0"}});
  expectAgreement(sc, runFixedBase(sc));
}

}  // namespace
}  // namespace castor
