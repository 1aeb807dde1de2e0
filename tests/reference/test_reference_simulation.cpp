// Tests plugin/src/reference/reference_simulation.cpp: whole-world checks against closed forms
// and conservation laws, and the paper's qualitative findings on the shipped scenes.
#include <gtest/gtest.h>

#include <cmath>

#include "castor/app/run.hpp"
#include "world_fixture.hpp"

using namespace castor;
using castor::test::runFor;
using castor::test::sceneWith;

namespace {

// Solves c2 u^2 + c1 u + c0 = F for u >= 0 (the CFD fit's terminal speed under a tow force).
double terminalSpeed(const std::array<double, 3>& c, double F) {
  return (-c[1] + std::sqrt(c[1] * c[1] - 4.0 * c[2] * (c[0] - F))) / (2.0 * c[2]);
}

std::vector<std::string> towSets(double F, double yaw_deg) {
  return {"gait.type=\"none\"", "hydro.feet=false", "hydro.limb_drag=false", "hydro.munk_moment=false", "ballast.mass=0",
          // The paper's body (scenes/paper_body.toml): a steep drag reaches its terminal speed in 15 s,
          // and the damping it estimated stills the start-up's pitching.
          "body.cfd_fit_x=[0.0, 0.2, 11.2]", "body.cfd_fit_z=[0.0, -0.5, 12.6]",
          "body.damping_linear=[0.0, 1.0, 1.0, 0.11, 0.14, 0.16]",
          "body.damping_quadratic=[0.0, 12.5, 22.0, 0.0043, 0.0074, 0.0060]", "body.tow_force=[" + std::to_string(F) + ", 0, 0]",
          "robot.initial_rpy_deg=[0, 0, " + std::to_string(yaw_deg) + "]", "simulation.duration=20", "analysis.settle_time=5"};
}

}  // namespace

TEST(ReferenceWorld, TowForceGivesTheTerminalSpeedOfTheCfdFit) {
  const double F = 0.83;  // N
  const scene::Scene sc = sceneWith(towSets(F, 0.0));
  reference::ReferenceSimulation sim(sc);
  runFor(sim, 15.0, sc.dt_s);
  const io::PostureSample s = sim.posture(nullptr);
  const double u_expected = terminalSpeed(sc.body.cfd.x, F);
  EXPECT_NEAR(s.v_B.x(), u_expected, 1e-3 * u_expected);
  EXPECT_GT(u_expected, 0.2);
}

TEST(ReferenceWorld, TerminalSpeedDoesNotDependOnHeading) {
  const double F = 0.61;
  std::vector<double> speeds;
  for (double yaw : {0.0, 37.0, 151.0, -98.0}) {
    const scene::Scene sc = sceneWith(towSets(F, yaw));
    reference::ReferenceSimulation sim(sc);
    runFor(sim, 15.0, sc.dt_s);
    const io::PostureSample s = sim.posture(nullptr);
    speeds.push_back(s.v_B.x());
    // The body keeps its heading: the velocity in the world points along the initial yaw.
    const Vec3 v_W = rotationFromEuler(s.euler) * s.v_B;
    EXPECT_NEAR(std::atan2(v_W.y(), v_W.x()), yaw * M_PI / 180.0, 1e-3) << "yaw " << yaw;
  }
  for (double u : speeds) EXPECT_NEAR(u, speeds[0], 1e-9 * speeds[0]);
}

TEST(ReferenceWorld, NeutrallyBuoyantStillRobotStaysPut) {
  // Without the scene's trim ballast, which is there to balance the swimming robot's lift.
  const scene::Scene sc = sceneWith({"gait.type=\"none\"", "simulation.duration=20", "analysis.settle_time=5", "ballast.mass=0"});
  reference::ReferenceSimulation sim(sc);
  runFor(sim, 10.0, sc.dt_s);
  const io::PostureSample s = sim.posture(nullptr);
  EXPECT_LT(s.p_WBo.norm(), 1e-3) << "moved " << s.p_WBo.transpose();
  EXPECT_LT(std::abs(s.euler.pitch_rad) + std::abs(s.euler.roll_rad), 1e-3);
  EXPECT_LT(s.v_B.norm(), 1e-4);
}

TEST(ReferenceWorld, FreeRobotInACurrentDriftsWithIt) {
  // Galilean invariance of a uniform steady current: the robot at rest in a current c moves
  // relative to the water exactly as a robot launched at -c in still water, and one launched at
  // c in the current drifts with it exactly as a still robot in still water stays put.
  const std::vector<std::string> common = {"gait.type=\"none\"", "simulation.duration=20", "analysis.settle_time=5",
                                           "ballast.mass=0"};  // neutrally buoyant, as untrimmed
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), common.begin(), common.end());
    return sceneWith(extra);
  };
  const scene::Scene in_current = with({"fluid.current=[0.23, -0.11, 0.04]"});
  const scene::Scene launched = with({"robot.initial_velocity=[-0.23, 0.11, -0.04]"});
  const scene::Scene drifting = with({"fluid.current=[0.23, -0.11, 0.04]", "robot.initial_velocity=[0.23, -0.11, 0.04]"});
  const scene::Scene still = with({});
  reference::ReferenceSimulation a(in_current), b(launched), c(drifting), d(still);
  const Vec3 current(0.23, -0.11, 0.04);
  for (int k = 0; k < 10; ++k) {
    runFor(a, 1.0, in_current.dt_s);
    runFor(b, 1.0, launched.dt_s);
    runFor(c, 1.0, drifting.dt_s);
    runFor(d, 1.0, still.dt_s);
    const io::PostureSample sa = a.posture(nullptr), sb = b.posture(nullptr), sc = c.posture(nullptr);
    const io::PostureSample sd = d.posture(nullptr);
    const Vec3 va = rotationFromEuler(sa.euler) * sa.v_B, vb = rotationFromEuler(sb.euler) * sb.v_B;
    const Vec3 vc = rotationFromEuler(sc.euler) * sc.v_B, vd = rotationFromEuler(sd.euler) * sd.v_B;
    EXPECT_LT((va - current - vb).norm(), 1e-9) << "t = " << sa.t_s;
    EXPECT_LT((sa.p_WBo - current * sa.t_s - sb.p_WBo).norm(), 1e-9) << "t = " << sa.t_s;
    EXPECT_LT((vc - current - vd).norm(), 1e-9) << "t = " << sc.t_s;
    EXPECT_LT((sc.p_WBo - current * sc.t_s - sd.p_WBo).norm(), 1e-9) << "t = " << sc.t_s;
  }
  // And the robot at rest in the current is carried along: its speed relative to the water falls
  // (to 12 % in 10 s with the hull's CFD drag, 1.41 u^2 + 0.06 u N on 5.4 kg with the added mass).
  const io::PostureSample s = a.posture(nullptr);
  EXPECT_LT((rotationFromEuler(s.euler) * s.v_B - current).norm(), 0.2 * current.norm());
}

TEST(ReferenceWorld, WithoutFluidAndGravityFreeJointsConserveEnergyAndMomentum) {
  // Start moving: no start-up ramp, so the joints have the gait's velocity at t = 0, and the
  // drive is off so nothing acts but the joints' internal forces.
  const scene::Scene sc =
      sceneWith({"simulation.gravity=[0, 0, 0]", "hydro.feet=false", "hydro.body=false", "hydro.buoyancy=false",
                 "hydro.added_mass=false", "hydro.limb_drag=false", "hydro.foot_added_mass=false", "drive.enabled=false",
                 "gait.ramp_cycles=0", "gait.type=\"alternate\""});
  reference::ReferenceSimulation sim(sc);
  const test::Mechanics m0 = test::mechanics(sim);
  ASSERT_GT(m0.kinetic_J, 1e-3);
  runFor(sim, 3.0, sc.dt_s);
  const test::Mechanics m1 = test::mechanics(sim);
  // Bullet integrates with semi-implicit Euler: the invariants drift at first order in dt.
  // Check they are kept to a small fraction and that the drift halves with the time step.
  const double p_scale = std::sqrt(2.0 * sc.robot.totalMass_kg() * m0.kinetic_J);  // m |v|
  const double dE = std::abs(m1.kinetic_J - m0.kinetic_J) / m0.kinetic_J;
  const double dP = (m1.momentum_W - m0.momentum_W).norm() / p_scale;
  const double dL = (m1.angular_momentum_W - m0.angular_momentum_W).norm() / p_scale;
  EXPECT_LT(dE, 1e-2);
  EXPECT_LT(dP, 1e-2);
  EXPECT_LT(dL, 1e-2);
  scene::Scene half = sc;
  half.dt_s = sc.dt_s / 2;
  reference::ReferenceSimulation fine(half);
  runFor(fine, 3.0, half.dt_s);
  const test::Mechanics m2 = test::mechanics(fine);
  EXPECT_NEAR(std::abs(m2.kinetic_J - m0.kinetic_J) / m0.kinetic_J, dE / 2, 0.2 * dE);
  EXPECT_NEAR((m2.momentum_W - m0.momentum_W).norm() / p_scale, dP / 2, 0.2 * dP);
}

TEST(ReferenceWorld, JointsTrackTheGaitWellUnderOneHundredthOfARadian) {
  for (const char* file : {"alternate.toml", "synchronous.toml"}) {
    const scene::Scene sc = sceneWith({"simulation.duration=12"}, file);
    reference::ReferenceSimulation sim(sc);
    runFor(sim, 12.0, sc.dt_s);
    EXPECT_LT(sim.maxTrackingError(), 0.01) << file;
    EXPECT_GT(sim.maxTrackingError(), 0.0) << file;
  }
}

TEST(ReferenceWorld, HalvingTheTimeStepChangesThePostureMuchLessThanItsAmplitude) {
  const scene::Scene coarse = sceneWith({"simulation.duration=12", "simulation.dt=0.001"});
  const scene::Scene fine = sceneWith({"simulation.duration=12", "simulation.dt=0.0005"});
  reference::ReferenceSimulation a(coarse), b(fine);
  double max_diff = 0.0, lo = 1e9, hi = -1e9;
  for (int k = 1; k <= 1200; ++k) {  // compare every 10 ms
    runFor(a, 0.01, coarse.dt_s);
    runFor(b, 0.01, fine.dt_s);
    const io::PostureSample sa = a.posture(nullptr), sb = b.posture(nullptr);
    max_diff = std::max({max_diff, std::abs(sa.euler.yaw_rad - sb.euler.yaw_rad), std::abs(sa.euler.roll_rad - sb.euler.roll_rad),
                         std::abs(sa.euler.pitch_rad - sb.euler.pitch_rad)});
    lo = std::min(lo, sa.euler.yaw_rad);
    hi = std::max(hi, sa.euler.yaw_rad);
  }
  EXPECT_LT(max_diff, 0.05 * (hi - lo)) << "max difference " << max_diff << " rad, yaw range " << hi - lo;
}

TEST(ReferenceWorld, FeetAddedMassOnTheRealizableBodyIsStableThroughTheCounterInertia) {
  // On the shipped body the webs' rotational added inertia, carried out on the legs, exceeds the
  // hull's (reference/web_counter_inertia.hpp): the bare lagged force diverged within 40 ms. With
  // the counter-inertia folded in, the run stays bounded, agrees with dt / 2 to a small fraction
  // of the swing, and the webs' added mass still moves the posture by much more than that.
  auto with = [](std::vector<std::string> extra) {
    std::vector<std::string> s = {"simulation.duration=6", "analysis.settle_time=2"};
    s.insert(s.end(), extra.begin(), extra.end());
    return sceneWith(s, "alternate.toml");
  };
  const scene::Scene coarse = with({"hydro.foot_added_mass=true", "simulation.dt=0.001"});
  const scene::Scene fine = with({"hydro.foot_added_mass=true", "simulation.dt=0.0005"});
  const scene::Scene without = with({"hydro.foot_added_mass=false", "simulation.dt=0.001"});
  reference::ReferenceSimulation a(coarse), b(fine), c(without);
  double max_diff = 0.0, max_effect = 0.0, lo = 1e9, hi = -1e9;
  for (int k = 1; k <= 600; ++k) {  // every 10 ms
    runFor(a, 0.01, coarse.dt_s);
    runFor(b, 0.01, fine.dt_s);
    runFor(c, 0.01, without.dt_s);
    ASSERT_EQ(a.divergence(), "") << "t = " << a.time();
    const io::PostureSample sa = a.posture(nullptr), sb = b.posture(nullptr), sc = c.posture(nullptr);
    for (double d :
         {sa.euler.roll_rad - sb.euler.roll_rad, sa.euler.pitch_rad - sb.euler.pitch_rad, sa.euler.yaw_rad - sb.euler.yaw_rad})
      max_diff = std::max(max_diff, std::abs(d));
    for (double d :
         {sa.euler.roll_rad - sc.euler.roll_rad, sa.euler.pitch_rad - sc.euler.pitch_rad, sa.euler.yaw_rad - sc.euler.yaw_rad})
      max_effect = std::max(max_effect, std::abs(d));
    lo = std::min({lo, sa.euler.roll_rad, sa.euler.yaw_rad});
    hi = std::max({hi, sa.euler.roll_rad, sa.euler.yaw_rad});
  }
  EXPECT_LT(max_diff, 0.02 * (hi - lo)) << "dt difference " << max_diff << " rad, swing " << hi - lo;
  EXPECT_GT(max_effect, 5.0 * max_diff) << "effect of the added mass " << max_effect << " rad";
  EXPECT_LT(a.maxTrackingError(), 0.01);
}

TEST(ReferenceWorld, FeetAddedMassStaysStableAtOneMillisecondAndConvergesWithTheStep) {
  // The webs' added mass is applied from the body's acceleration of the last step, carried out to
  // the web by the gait's joint accelerations. With webs 2.5 times the shipped area (extended
  // m_a = 0.63 kg, ten times the 0.06 kg foot) the run stays bounded at dt = 1 ms and agrees with
  // dt = 0.5 ms to a small fraction of the swing, while the force is large enough to move it.
  const std::vector<std::string> big = {"hydro.foot_added_mass=true",
                                        "simulation.duration=8",
                                        "analysis.settle_time=2",
                                        "feet.left_foot.area_extended=0.012",
                                        "feet.right_foot.area_extended=0.012",
                                        "feet.left_foot.area_contracted=0.004",
                                        "feet.right_foot.area_contracted=0.004"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> s = big;
    s.insert(s.end(), extra.begin(), extra.end());
    return sceneWith(s, "paper_inertia.toml");
  };
  const scene::Scene coarse = with({"simulation.dt=0.001"}), fine = with({"simulation.dt=0.0005"});
  const scene::Scene without = with({"simulation.dt=0.001", "hydro.foot_added_mass=false"});
  reference::ReferenceSimulation a(coarse), b(fine), c(without);
  double max_diff = 0.0, max_effect = 0.0, lo = 1e9, hi = -1e9;
  for (int k = 1; k <= 800; ++k) {  // every 10 ms
    runFor(a, 0.01, coarse.dt_s);
    runFor(b, 0.01, fine.dt_s);
    runFor(c, 0.01, without.dt_s);
    ASSERT_EQ(a.divergence(), "") << "t = " << a.time();
    const io::PostureSample sa = a.posture(nullptr), sb = b.posture(nullptr), sc = c.posture(nullptr);
    for (double d :
         {sa.euler.roll_rad - sb.euler.roll_rad, sa.euler.pitch_rad - sb.euler.pitch_rad, sa.euler.yaw_rad - sb.euler.yaw_rad})
      max_diff = std::max(max_diff, std::abs(d));
    for (double d :
         {sa.euler.roll_rad - sc.euler.roll_rad, sa.euler.pitch_rad - sc.euler.pitch_rad, sa.euler.yaw_rad - sc.euler.yaw_rad})
      max_effect = std::max(max_effect, std::abs(d));
    lo = std::min({lo, sa.euler.roll_rad, sa.euler.yaw_rad});
    hi = std::max({hi, sa.euler.roll_rad, sa.euler.yaw_rad});
  }
  EXPECT_LT(max_diff, 0.05 * (hi - lo)) << "dt difference " << max_diff << " rad, swing " << hi - lo;
  EXPECT_GT(max_effect, 5.0 * max_diff) << "effect of the added mass " << max_effect << " rad";
  EXPECT_LT(a.maxTrackingError(), 0.01);
}
