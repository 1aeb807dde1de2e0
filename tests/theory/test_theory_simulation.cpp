// Tests plugin/src/theory/theory_simulation.cpp on its own: no input keeps the body at rest, a
// constant tow force settles at the CFD fit's terminal speed, the result does not depend on the
// robot's heading, the RK4 integration converges at fourth order on a smooth problem and is
// converged at the scene's step on the shipped one, and runs are deterministic.

#include <gtest/gtest.h>

#include <cmath>

#include "castor/theory/leg_terms_table.hpp"
#include "castor/theory/posture_dynamics.hpp"
#include "castor/theory/theory_simulation.hpp"
#include "test_scenes.hpp"

namespace castor {
namespace {

theory::BodyState run(const scene::Scene& sc, double until_s) {
  theory::TheorySimulation th(sc);
  while (th.time() < until_s - 0.5 * sc.dt_s) th.step();
  return th.state();
}

double stateDistance(const theory::BodyState& a, const theory::BodyState& b) { return (a.pack() - b.pack()).norm(); }

TEST(TheorySimulation, NoInputKeepsTheBodyAtRest) {
  // Joints held at their offsets, still water, no tow, no gravity: nothing may move the body,
  // with every force law and the added mass still switched on.
  const scene::Scene sc = test::paperScene("alternate.toml", {{"gait.type", "none"},
                                                              {"simulation.gravity", "[0.0, 0.0, 0.0]"},
                                                              {"simulation.duration", "1.0"},
                                                              {"analysis.settle_time", "0.5"}});
  const theory::BodyState x = run(sc, 1.0);
  EXPECT_EQ(x.pack(), theory::BodyState{}.pack());
}

TEST(TheorySimulation, TrimmedRobotWithHeldJointsRisesByItsResidualBuoyancyOnly) {
  // With gravity and buoyancy the shipped robot is trimmed neutral and level at the gait's offsets
  // (tools/generate_robot.py, to the mesh volumes' precision). The residual net buoyancy
  // F = g (rho sum V - sum m) is all that may move it: straight up against the heave damping,
  // z(T) = (F / d) (T - tau (1 - exp(-T / tau))), tau = (m + m_a,z) / d (the quadratic term is
  // negligible at these speeds), and it must not turn.
  const double T = 3.0;
  // The robot as generated, neutral, without the scene's trim ballast for swimming. The slanted
  // legs' cross-flow drag and the webs' added mass would turn part of the rise into a sideways push
  // (the closed form has the heave damping only), so they are off here.
  const scene::Scene sc = test::paperScene("alternate.toml", {{"gait.type", "none"},
                                                              {"simulation.duration", "3.0"},
                                                              {"analysis.settle_time", "1.0"},
                                                              {"ballast.mass", "0"},
                                                              {"hydro.limb_drag", "false"},
                                                              {"hydro.foot_added_mass", "false"}});
  double volume = 0.0;
  for (const scene::LinkBuoyancy& b : sc.link_buoyancy) volume += b.volume_m3;
  const double g = -sc.gravity_W.z(), m = sc.robot.totalMass_kg();
  const double F = g * (sc.density_kgm3 * volume - m);
  const double d = sc.body.damping.linear[2], tau = (m + sc.body.added_mass[2]) / d;
  const double z_expected = (F / d) * (T - tau * (1.0 - std::exp(-T / tau)));
  ASSERT_LT(std::abs(F), 1e-5 * m * g) << "the shipped robot is not trimmed neutral";
  const theory::BodyState x = run(sc, T);
  EXPECT_NEAR(x.p_WBo.z(), z_expected, 0.02 * std::abs(z_expected) + 1e-9) << "residual buoyancy " << F << " N";
  EXPECT_LT(x.p_WBo.head<2>().norm(), 0.01 * std::abs(z_expected) + 1e-9);
  EXPECT_LT(x.rpy_rad.norm(), 1e-5);
}

TEST(TheorySimulation, ConstantTowForceReachesTheCfdFitsTerminalSpeed) {
  // Feet, limb drag and the Munk wrench off and joints held: the tow force meets only the body's CFD fit, X = 11.2 u^2 + 0.2 u,
  // and the fit's lift F_z = 12.6 u^2 - 0.5 u meets the heave damping, F_z = d_l w + d_q w |w|.
  // Both act at the body's centre of mass, above the whole robot's (the legs hang), so the
  // start-up pitches the robot, and pitching trades u against w for tens of seconds. Neither
  // terminal speed depends on the rotational damping or on gravity: without gravity and with
  // strong rotational damping the pitching dies within a second.
  const double X = 1.7;
  const scene::Scene sc = test::paperScene("alternate.toml", {{"gait.type", "none"},
                                                              {"ballast.mass", "0"},  // centre of mass at the body origin
                                                              {"hydro.feet", "false"},
                                                              // the webs' own Munk moment would pitch the body
                                                              {"hydro.foot_added_mass", "false"},
                                                              {"hydro.limb_drag", "false"},
                                                              {"hydro.munk_moment", "false"},
                                                              {"simulation.gravity", "[0.0, 0.0, 0.0]"},
                                                              {"body.damping_linear", "[0.0, 1.0, 1.0, 5.0, 5.0, 5.0]"},
                                                              // the paper's fit: drag and lift, both terminal speeds in 15 s
                                                              {"body.cfd_fit_x", "[0.0, 0.2, 11.2]"},
                                                              {"body.cfd_fit_z", "[0.0, -0.5, 12.6]"},
                                                              {"body.tow_force", "[" + std::to_string(X) + ", 0.0, 0.0]"},
                                                              {"simulation.duration", "15.0"},
                                                              {"analysis.settle_time", "5.0"}});
  auto positiveRoot = [](double c0, double c1, double c2) { return (-c1 + std::sqrt(c1 * c1 - 4.0 * c2 * c0)) / (2.0 * c2); };
  const hydro::CfdFit& fit = sc.body.cfd;
  const double u = positiveRoot(fit.x[0] - X, fit.x[1], fit.x[2]);
  const double F_z = fit.z[0] + fit.z[1] * u + fit.z[2] * u * u;
  const double w = positiveRoot(-F_z, sc.body.damping.linear[2], sc.body.damping.quadratic[2]);
  const theory::BodyState x = run(sc, 15.0);
  EXPECT_NEAR(x.v_B.x(), u, 1e-7 * u);
  EXPECT_NEAR(x.v_B.z(), w, 1e-7 * w);
  EXPECT_NEAR(x.v_B.y(), 0.0, 1e-12);
  EXPECT_LT(x.omega_B.norm(), 1e-9);
}

TEST(TheorySimulation, PostureDoesNotDependOnTheRobotsHeadingOrPosition) {
  auto at = [](const std::string& yaw_deg, const std::string& position) {
    return test::paperScene("alternate.toml", {{"robot.initial_rpy_deg", "[0.0, 0.0, " + yaw_deg + "]"},
                                               {"robot.initial_position", position},
                                               {"simulation.duration", "2.0"},
                                               {"analysis.settle_time", "1.0"}});
  };
  const scene::Scene a = at("0.0", "[0.0, 0.0, 0.0]"), b = at("73.0", "[2.5, -1.0, 0.7]");
  const theory::BodyState xa = run(a, 2.0), xb = run(b, 2.0);
  const double yaw0 = 73.0 * M_PI / 180.0;
  EXPECT_GT(xa.rpy_rad.norm(), 0.01);  // the posture does swing
  EXPECT_NEAR(xb.rpy_rad.x(), xa.rpy_rad.x(), 1e-9);
  EXPECT_NEAR(xb.rpy_rad.y(), xa.rpy_rad.y(), 1e-9);
  EXPECT_NEAR(xb.rpy_rad.z() - yaw0, xa.rpy_rad.z(), 1e-9);
  EXPECT_LT((xb.v_B - xa.v_B).norm(), 1e-9);
  EXPECT_LT((xb.omega_B - xa.omega_B).norm(), 1e-9);
  // The path is the same path turned by the heading.
  const Vec3 d_a = xa.p_WBo, d_b = Eigen::AngleAxisd(-yaw0, Vec3::UnitZ()) * (xb.p_WBo - Vec3(2.5, -1.0, 0.7));
  EXPECT_LT((d_b - d_a).norm(), 1e-9);
}

// The drive's bandwidth only matters to the reference; lower it so the loader accepts big steps.
scene::Scene synchronousAt(double dt, std::vector<scene::Override> more = {}) {
  return test::paperScene("synchronous.toml", test::concat({{"simulation.dt", std::to_string(dt)},
                                                            {"simulation.duration", "1.2"},
                                                            {"analysis.settle_time", "0.5"},
                                                            {"drive.bandwidth_hz", "5.0"},
                                                            {"output.sample_rate", "10.0"}},
                                                           more));
}

TEST(TheorySimulation, RungeKuttaConvergesAtFourthOrderOnASmoothProblem) {
  // The CFD lift fit's -0.5 |u| term has a kink at u = 0, which the surge speed crosses during the
  // start-up; a kink caps any fixed-step method's order where it is crossed, so drop that term
  // here. 1.2 s spans the gait's start-up ramp and web switches (resolved from dt = 2 ms: the
  // switch lasts 50 ms). Errors against dt = 0.125 ms over a factor 4 in dt.
  // The shipped feet's table is piecewise linear in the angle of attack, so its rows are kinks
  // too: use the smooth flat-plate law here.
  const std::vector<scene::Override> smooth = {{"body.cfd_fit_z", "[0.0, 0.0, 12.6]"},
                                               {"feet.left_foot.coefficients", "\"flat_plate\""},
                                               {"feet.right_foot.coefficients", "\"flat_plate\""}};
  const theory::BodyState fine = run(synchronousAt(0.000125, smooth), 1.2);
  const double e_coarse = stateDistance(run(synchronousAt(0.002, smooth), 1.2), fine);
  const double e_fine = stateDistance(run(synchronousAt(0.0005, smooth), 1.2), fine);
  const double order = std::log(e_coarse / e_fine) / std::log(4.0);
  EXPECT_GT(order, 3.5) << "errors " << e_coarse << ", " << e_fine;
  EXPECT_LT(order, 5.0) << "errors " << e_coarse << ", " << e_fine;
}

TEST(TheorySimulation, ShippedSceneIsConvergedAtItsTimeStep) {
  // With every force law as shipped (kinks included), the state at the scene's dt = 1 ms is within
  // 1e-6 (m, rad, m/s, rad/s) of a four times finer step's after the start-up (measured 4.7e-7
  // with the feet's CFD-fitted table, whose slope changes at every 15-degree node; 2.9e-8 with the
  // steady plate's smooth one): the theory's own discretisation is negligible next to the
  // reference-theory differences (1e-4 rad and up).
  const theory::BodyState fine = run(synchronousAt(0.00025), 1.2);
  EXPECT_LT(stateDistance(run(synchronousAt(0.001), 1.2), fine), 1e-6);
}

TEST(TheorySimulation, AloneStepDividesTheGaitPeriodSoOnePeriodIsStillTabulated) {
  // A stroke frequency whose period is no whole number of milliseconds: the step is the largest
  // not above theory.max_dt that fits the period a whole number of times, and the leg terms of one
  // period are stored and complete after the ramp.
  const double f_hz = 0.87;
  const scene::Scene sc = test::paperScene(
      "alternate.toml",
      {{"gait.frequency", "0.87"}, {"theory.max_dt", "0.005"}, {"simulation.duration", "4.0"}, {"analysis.settle_time", "2.0"}});
  const double h = theory::TheorySimulation::aloneStep(sc);
  const double steps_per_period = 1.0 / (f_hz * h);
  EXPECT_LE(h, 0.005);
  EXPECT_GT(h, 0.005 * (1.0 - 1.0 / steps_per_period) - 1e-15);  // no smaller than it must be
  EXPECT_NEAR(steps_per_period, std::round(steps_per_period), 1e-9 * steps_per_period);
  theory::TheorySimulation th(sc, sc.theory, theory::TheorySimulation::Evaluation::tabulated, h);
  EXPECT_EQ(th.legTerms().periodHalfSteps(), 2 * std::llround(steps_per_period));
  while (th.time() < 3.0) th.step();
  EXPECT_TRUE(th.legTerms().complete());
  // Without max_dt the step is the scene's.
  EXPECT_EQ(theory::TheorySimulation::aloneStep(test::paperScene("alternate.toml", {})), 0.001);
}

TEST(TheorySimulation, StateBetweenStepsFollowsTheFineRunToTheIntegratorsOrder) {
  // The cubic Hermite interpolant of a 5 ms step against a 0.5 ms run at the same instants, in the
  // stroke (t around 1.5 s, the body turning at about 1 rad/s, the webs switching): within 5e-5
  // (m, rad, m/s, rad/s; measured 3.4e-5, mostly the angular velocity; 4.9e-6 with the hull damping
  // estimated before castor's CFD, 60-100 times the CFD's, which kept the swing smaller), a
  // twenty-thousandth of the swing; at the step's ends it is the step's state.
  const scene::Scene sc = test::paperScene("alternate.toml", {{"simulation.duration", "2.0"}, {"analysis.settle_time", "1.0"}});
  theory::TheorySimulation coarse(sc, sc.theory, theory::TheorySimulation::Evaluation::tabulated, 0.005);
  theory::TheorySimulation fine(sc, sc.theory, theory::TheorySimulation::Evaluation::tabulated, 0.0005);
  while (coarse.time() < 1.5 - 1e-9) coarse.step();
  const double t0 = coarse.time() - coarse.stepSize();
  EXPECT_EQ(coarse.stateAt(coarse.time()).pack(), coarse.state().pack());
  double worst = 0.0;
  for (int k = 1; k < 10; ++k) {
    const double t = t0 + 0.0005 * k;
    while (fine.time() < t - 1e-9) fine.step();
    worst = std::max(worst, stateDistance(coarse.stateAt(t), fine.state()));
  }
  EXPECT_LT(worst, 5e-5);
  EXPECT_GT(worst, 0.0);  // the instants are really between the coarse steps
}

TEST(TheorySimulation, RunsAreDeterministic) {
  const scene::Scene sc = test::paperScene("alternate.toml", {{"simulation.duration", "1.0"}, {"analysis.settle_time", "0.5"}});
  EXPECT_EQ(run(sc, 1.0).pack(), run(sc, 1.0).pack());
}

}  // namespace
}  // namespace castor
