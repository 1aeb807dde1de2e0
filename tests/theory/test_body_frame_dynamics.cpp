// Tests plugin/src/theory/body_frame_dynamics.cpp, leg_motion.cpp and leg_terms_table.cpp: the
// body-frame evaluation from the legs' time-only terms gives the rates of the straightforward
// Newton-Euler evaluation (PostureDynamics::evaluate) to round-off, for every option of the model
// on general states; the stored gait period reads back the terms of the same phase; and a run
// with the stored period stays within the accumulated time's round-off of the straightforward run.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "castor/core/euler.hpp"
#include "castor/theory/body_frame_dynamics.hpp"
#include "castor/theory/leg_motion.hpp"
#include "castor/theory/leg_terms_table.hpp"
#include "castor/theory/posture_dynamics.hpp"
#include "castor/theory/theory_simulation.hpp"
#include "test_scenes.hpp"

namespace castor {
namespace {

using TS = scene::TheorySpec;
using Evaluation = theory::TheorySimulation::Evaluation;

// General values, no zeros that could hide a missing term: a pitched, rolled, turning body
// moving in all six directions.
std::vector<theory::BodyState> generalStates() {
  std::vector<theory::BodyState> xs(3);
  xs[0].p_WBo = Vec3(0.7, -0.4, 1.1);
  xs[0].rpy_rad = Vec3(0.12, -0.21, 0.83);
  xs[0].v_B = Vec3(0.31, -0.06, 0.11);
  xs[0].omega_B = Vec3(0.23, -0.34, 0.17);
  xs[1].p_WBo = Vec3(-2.1, 0.3, -0.6);
  xs[1].rpy_rad = Vec3(-0.45, 0.38, -2.6);
  xs[1].v_B = Vec3(-0.12, 0.21, -0.27);  // backing up: the CFD fit's other branch
  xs[1].omega_B = Vec3(-0.9, 0.52, -0.61);
  xs[2].p_WBo = Vec3(0.05, 0.02, -0.03);
  xs[2].rpy_rad = Vec3(1.1, -1.2, 4.0);  // far from level, yaw past a turn
  xs[2].v_B = Vec3(0.55, 0.04, -0.02);
  xs[2].omega_B = Vec3(0.05, 1.3, -0.2);
  return xs;
}

// A scene that exercises every load: an accelerating current, tow force, centre of pressure off
// the centre of mass, body centre of mass off the frame origin, several blade elements per foot.
scene::Scene generalScene(const std::string& file, bool fixed_base = false) {
  scene::Scene sc = test::paperScene(file, {{"fluid.current", "[0.05, -0.03, 0.02]"},
                                            {"fluid.current_gust.amplitude", "[0.02, 0.01, 0.0]"},
                                            {"fluid.current_gust.frequency", "0.7"},
                                            {"body.tow_force", "[0.4, 0.1, -0.2]"},
                                            {"body.centre_of_pressure", "[0.03, 0.0, 0.01]"},
                                            {"feet.left_foot.blade_elements", "3"},
                                            {"feet.right_foot.blade_elements", "2"},
                                            {"hydro.foot_added_mass", "true"},  // off in the shipped robot, covered here
                                            {"robot.fixed_base", fixed_base ? "true" : "false"}});
  sc.robot.links[0].inertial.com_L = Vec3(0.004, -0.002, 0.006);
  return sc;
}

// One instant's terms with their storage (LegMotion::compute fills them).
struct InstantTerms {
  theory::LegTerms legs;
  std::vector<theory::FootElementTerms> elements;
  std::vector<theory::LimbSegmentTerms> limbs;
  std::vector<theory::FootMassTerms> masses;
  explicit InstantTerms(const theory::LegMotion& m)
      : elements(m.numElements()), limbs(m.numLimbSegments()), masses(m.numFootMasses()) {}
  void compute(theory::LegMotion& m, double t) { m.compute(t, legs, elements.data(), limbs.data(), masses.data()); }
  theory::LegInstant view() const { return {&legs, elements.data(), limbs.data(), masses.data()}; }
};

struct Variant {
  std::string name;
  TS spec;
};

std::vector<Variant> variants() {
  std::vector<Variant> v;
  v.push_back({"full fidelity", TS{}});
  TS s;
  s.mass_matrix = TS::MassMatrix::paper_full;
  v.push_back({"paper_full", s});
  s = TS{};
  s.mass_matrix = TS::MassMatrix::paper_diagonal;
  v.push_back({"paper_diagonal", s});
  s = TS{};
  s.kinematics = TS::Kinematics::small_angle;
  v.push_back({"small_angle", s});
  s = TS{};
  s.body_motion_feedback = false;
  v.push_back({"no feedback", s});
  s = TS{};
  s.hydrostatics = false;
  v.push_back({"no hydrostatics", s});
  s = TS{};
  s.point_masses = true;
  v.push_back({"point masses", s});
  s = TS{};
  s.foot_force_at_centre = true;
  v.push_back({"foot at centre", s});
  s.point_masses = true;
  s.mass_matrix = TS::MassMatrix::paper_diagonal;
  s.body_motion_feedback = false;
  s.kinematics = TS::Kinematics::small_angle;
  v.push_back({"paper-faithful, hydrostatics kept", s});
  s.hydrostatics = false;
  v.push_back({"paper-faithful", s});
  return v;
}

// |a - b| within tol of the larger vector's size (at least 1).
void expectClose(const Vec6& a, const Vec6& b, double tol, const std::string& what) {
  const double scale = std::max({1.0, a.norm(), b.norm()});
  EXPECT_LT((a - b).norm(), tol * scale) << what << "\n  body frame   " << a.transpose() << "\n  Newton-Euler " << b.transpose();
}

void compareAllVariants(const scene::Scene& sc, const std::vector<double>& times) {
  const gait::Gait gait = sc.makeGait();
  for (const Variant& var : variants()) {
    theory::PostureDynamics dyn(sc, var.spec, gait);
    theory::LegMotion motion(dyn);
    const theory::BodyFrameDynamics fast(dyn);
    InstantTerms terms(motion);
    for (double t : times) {
      terms.compute(motion, t);
      for (const theory::BodyState& x : generalStates()) {
        const theory::Rates slow = dyn.evaluate(t, x, nullptr);
        const theory::Rates quick = fast.evaluate(terms.view(), t, x);
        const std::string what = var.name + " at t = " + std::to_string(t);
        expectClose(quick.nu_dot_B, slow.nu_dot_B, 1e-12, what + ": nu'");
        expectClose(quick.eta_dot, slow.eta_dot, 1e-12, what + ": eta'");
        expectClose(quick.accel_W, slow.accel_W, 1e-12, what + ": A");
        EXPECT_EQ(quick.cfd_extrapolated, slow.cfd_extrapolated) << what;
      }
    }
  }
}

TEST(BodyFrameDynamics, EqualsTheNewtonEulerEvaluationForEveryOptionOnGeneralStates) {
  // During the start-up ramp and after it, at a web switch (t = 1.45 s is the end of a power
  // stroke of the 0.45 power-stroke fraction), for both gaits.
  compareAllVariants(generalScene("alternate.toml"), {0.0, 0.37, 1.37, 1.45, 2.918});
  compareAllVariants(generalScene("synchronous.toml"), {0.61, 3.2});
}

TEST(BodyFrameDynamics, EqualsTheNewtonEulerEvaluationInTheShippedScene) {
  // Still water, one blade element, body centre of mass as the URDF has it.
  const scene::Scene sc = test::paperScene("alternate.toml", {});
  compareAllVariants(sc, {0.25, 1.8});
}

TEST(BodyFrameDynamics, HeldBodyHasNoRates) {
  const scene::Scene sc = generalScene("alternate.toml", /*fixed_base=*/true);
  const gait::Gait gait = sc.makeGait();
  theory::PostureDynamics dyn(sc, sc.theory, gait);
  theory::LegMotion motion(dyn);
  const theory::BodyFrameDynamics fast(dyn);
  InstantTerms terms(motion);
  terms.compute(motion, 1.3);
  const theory::Rates r = fast.evaluate(terms.view(), 1.3, generalStates()[0]);
  EXPECT_EQ(r.nu_dot_B, Vec6::Zero());
  EXPECT_EQ(r.eta_dot, Vec6::Zero());
}

TEST(LegMotion, MassMatrixInverseIsTheStraightforwardMassMatrixInBodyAxes) {
  const scene::Scene sc = generalScene("alternate.toml");
  const gait::Gait gait = sc.makeGait();
  for (const Variant& var : variants()) {
    theory::PostureDynamics dyn(sc, var.spec, gait);
    theory::LegMotion motion(dyn);
    InstantTerms terms(motion);
    const theory::LegTerms& legs = terms.legs;
    const double t = 1.71;
    terms.compute(motion, t);
    Eigen::VectorXd q(static_cast<Eigen::Index>(sc.robot.numJoints()));
    for (Eigen::Index j = 0; j < q.size(); ++j) q[j] = gait.joint(static_cast<std::size_t>(j), t).q_rad;
    const Mat3 R = rotationFromEuler({0.3, -0.2, 0.9});
    Mat6 T = Mat6::Zero();
    T.topLeftCorner<3, 3>() = R;
    T.bottomRightCorner<3, 3>() = R;
    const Mat6 M_B = T.transpose() * dyn.massMatrix_W(R, q, t) * T;
    EXPECT_LT((legs.A_from_W_B * M_B - Mat6::Identity()).norm(), 1e-12) << var.name;
  }
}

TEST(LegMotion, LegRatesAreTheTimeDerivativesOfTheLegTerms) {
  // Central differences of the terms over +-1e-5 s against the rates the terms carry: the
  // closed-form derivatives of I_L and h_rel (truncation error ~ (1e-5)^2 times the third
  // derivative, round-off ~ 1e-16 / 1e-5).
  const scene::Scene sc = generalScene("alternate.toml");
  const gait::Gait gait = sc.makeGait();
  theory::PostureDynamics dyn(sc, sc.theory, gait);
  theory::LegMotion motion(dyn);
  InstantTerms now(motion), minus(motion), plus(motion);
  const std::vector<theory::FootElementTerms>&e = now.elements, &e_minus = minus.elements, &e_plus = plus.elements;
  const theory::LegTerms &L = now.legs, &Lm = minus.legs, &Lp = plus.legs;
  for (double t : {0.43, 1.37, 2.05}) {
    const double dt = 1e-5;
    now.compute(motion, t);
    minus.compute(motion, t - dt);
    plus.compute(motion, t + dt);
    const double tol = 1e-7;
    EXPECT_LT(((Lp.mc_B - Lm.mc_B) / (2 * dt) - L.mc_dot_B).norm(), tol * std::max(1.0, L.mc_dot_B.norm()));
    EXPECT_LT(((Lp.J_B - Lm.J_B) / (2 * dt) - L.J_dot_B).norm(), tol * std::max(1.0, L.J_dot_B.norm()));
    EXPECT_LT(((Lp.h_rel_B - Lm.h_rel_B) / (2 * dt) - L.h_rel_dot_B).norm(), tol * std::max(1.0, L.h_rel_dot_B.norm()));
    for (std::size_t k = 0; k < e.size(); ++k)
      EXPECT_LT(((e_plus[k].p_B - e_minus[k].p_B) / (2 * dt) - e[k].u_B).norm(), tol * std::max(1.0, e[k].u_B.norm()));
    ASSERT_GT(now.limbs.size(), 0u);
    std::size_t turning = 0;  // the hind legs' segments turn; the forelimbs are held
    for (std::size_t k = 0; k < now.limbs.size(); ++k) {
      // The start moves at u, the axis turns at w_rel: the end moves at u + L du_ds.
      const theory::LimbSegmentTerms &g = now.limbs[k], &gp = plus.limbs[k], &gm = minus.limbs[k];
      EXPECT_LT(((gp.p_B - gm.p_B) / (2 * dt) - g.u_B).norm(), tol * std::max(1.0, g.u_B.norm()));
      const Vec3 end_rate = (gp.p_B + gp.length_m * gp.e_B - gm.p_B - gm.length_m * gm.e_B) / (2 * dt);
      const Vec3 u_end = g.u_B + g.length_m * g.du_ds_B;
      EXPECT_LT((end_rate - u_end).norm(), tol * std::max(1.0, u_end.norm()));
      turning += g.du_ds_B.norm() > 0.0;
    }
    EXPECT_GE(turning, 4u);
    ASSERT_GT(now.masses.size(), 0u);
    for (std::size_t k = 0; k < now.masses.size(); ++k) {
      const theory::FootMassTerms& m = now.masses[k];
      EXPECT_LT(((plus.masses[k].p_B - minus.masses[k].p_B) / (2 * dt) - m.u_B).norm(), tol * std::max(1.0, m.u_B.norm()));
      EXPECT_LT(((plus.masses[k].u_B - minus.masses[k].u_B) / (2 * dt) - m.a_rel_B).norm(),
                1e-6 * std::max(1.0, m.a_rel_B.norm()));
    }
  }
}

TEST(LegTermsTable, StoresOneGaitPeriodAfterTheRampAndReadsBackTheSamePhase) {
  const scene::Scene sc = test::paperScene("alternate.toml", {{"gait.ramp_cycles", "0.5"}});
  const gait::Gait gait = sc.makeGait();
  theory::PostureDynamics dyn(sc, sc.theory, gait);
  theory::LegMotion motion(dyn);
  theory::LegTermsTable table(motion, sc.gait, sc.dt_s, /*tabulate=*/true);
  const double h = sc.dt_s;
  const std::int64_t N = table.periodHalfSteps();
  ASSERT_EQ(N, std::llround(2.0 / (sc.gait.frequency_hz * h)));
  // The first stored instant is past the ramp's end, 0.5 cycles.
  EXPECT_GT(table.firstStoredHalfStep() * 0.5 * h, 0.5 / sc.gait.frequency_hz);
  // Walk the half steps as TheorySimulation does, with the time accumulated step by step.
  double t = 0.0;
  InstantTerms direct_terms(motion);
  const theory::LegTerms& direct = direct_terms.legs;
  const std::vector<theory::FootElementTerms>& direct_el = direct_terms.elements;
  const std::int64_t steps = table.firstStoredHalfStep() / 2 + N;  // through the stored period and beyond
  for (std::int64_t k = 0; k < steps + N / 2; ++k, t += h) {
    for (int s = 0; s < 3; ++s) {
      const std::int64_t j = 2 * k + s;
      const double ts = s == 0 ? t : s == 1 ? t + 0.5 * h : t + h;
      const theory::LegTermsTable::View v = table.at(j, ts);
      if (k % 97 != 0) continue;  // spot checks
      direct_terms.compute(motion, ts);
      // Stored terms are those of an instant a whole number of periods earlier: equal to the
      // direct ones up to the gait's periodicity in floating point and the time's round-off.
      const double tol = 1e-9;
      EXPECT_LT((v.legs->h_rel_dot_B - direct.h_rel_dot_B).norm(), tol * std::max(1.0, direct.h_rel_dot_B.norm())) << j;
      EXPECT_LT((v.legs->A_from_W_B - direct.A_from_W_B).norm(), tol * direct.A_from_W_B.norm()) << j;
      for (std::size_t e = 0; e < direct_el.size(); ++e) {
        EXPECT_LT((v.elements[e].u_B - direct_el[e].u_B).norm(), tol * std::max(1.0, direct_el[e].u_B.norm())) << j;
        EXPECT_NEAR(v.elements[e].area_m2, direct_el[e].area_m2, tol * direct_el[e].area_m2) << j;
      }
    }
  }
  EXPECT_TRUE(table.complete());
}

TEST(LegTermsTable, StoresNothingWhenThePeriodIsNotAWholeNumberOfHalfSteps) {
  const scene::Scene sc = test::paperScene("alternate.toml", {{"gait.frequency", "0.7"}});
  const gait::Gait gait = sc.makeGait();
  theory::PostureDynamics dyn(sc, sc.theory, gait);
  theory::LegMotion motion(dyn);
  const theory::LegTermsTable table(motion, sc.gait, sc.dt_s, /*tabulate=*/true);
  // 2 / (0.7 Hz x 1 ms) = 2857.14... half steps.
  EXPECT_EQ(table.periodHalfSteps(), 0);
}

// Largest difference of the state between two evaluations over a run, relative to the state.
double runDifference(const scene::Scene& sc, Evaluation a, Evaluation b, double duration_s) {
  theory::TheorySimulation sa(sc, sc.theory, a), sb(sc, sc.theory, b);
  double diff = 0.0, scale = 1e-300;
  for (int k = 0; k < static_cast<int>(std::lround(duration_s / sc.dt_s)); ++k) {
    sa.step();
    sb.step();
    diff = std::max(diff, (sa.state().pack() - sb.state().pack()).cwiseAbs().maxCoeff());
    scale = std::max(scale, sa.state().pack().cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(sa.time(), sb.time());
  return diff / scale;
}

TEST(TheorySimulation, BodyFrameRunEqualsTheNewtonEulerRunToRoundOff) {
  const scene::Scene sc = generalScene("alternate.toml");
  EXPECT_LT(runDifference(sc, Evaluation::body_frame, Evaluation::newton_euler, 1.5), 1e-12);
}

TEST(TheorySimulation, TabulatedRunStaysWithinTheTimesRoundOffOfTheDirectRun) {
  // Still water and the shipped gait, for 8 s: the stored period is read back from 2 s on. The
  // accumulated time strays from k h by some 1e-12 s here; the gait moves the legs at ~5 rad/s,
  // so terms read back differ by ~1e-11 relative and the state by about as much.
  const scene::Scene sc = test::paperScene("alternate.toml", {});
  theory::TheorySimulation th(sc, sc.theory, Evaluation::tabulated);
  const double d = runDifference(sc, Evaluation::tabulated, Evaluation::body_frame, 8.0);
  EXPECT_LT(d, 1e-9);
  // And it does store and read: the tabulated run is not the direct one in disguise.
  for (int k = 0; k < 2100; ++k) th.step();
  EXPECT_TRUE(th.legTerms().complete());
}

TEST(TheorySimulation, LegOutputsComeFromTheNewtonEulerRecursion) {
  const scene::Scene sc = generalScene("alternate.toml");
  theory::TheorySimulation th(sc);
  for (int k = 0; k < 137; ++k) th.step();
  const theory::BodyState x_before = th.state();
  const double t_before = th.time();
  th.step();
  const gait::Gait gait = sc.makeGait();
  theory::PostureDynamics dyn(sc, sc.theory, gait);
  theory::LegOutputs expected_start, expected_now;
  dyn.evaluate(t_before, x_before, &expected_start);
  const theory::Rates rates_now = dyn.evaluate(th.time(), th.state(), &expected_now);
  // At the step's start: the recursion itself.
  EXPECT_EQ(th.legsAtStepStart().torque_Nm, expected_start.torque_Nm);
  // At its end: the recursion at the body-frame acceleration the next step starts from, which is
  // the recursion's own to round-off.
  const theory::LegOutputs& now = th.legsNow();
  const double torque_scale = expected_now.torque_Nm.cwiseAbs().maxCoeff();
  EXPECT_GT(torque_scale, 1e-3);
  EXPECT_LT((now.torque_Nm - expected_now.torque_Nm).cwiseAbs().maxCoeff(), 1e-12 * torque_scale);
  EXPECT_LT((now.hips_on_body_B.force_N - expected_now.hips_on_body_B.force_N).norm(),
            1e-12 * expected_now.hips_on_body_B.force_N.norm());
  EXPECT_LT((th.ratesNow().accel_W - rates_now.accel_W).norm(), 1e-12 * rates_now.accel_W.norm());
  EXPECT_EQ(now.qd_radps, expected_now.qd_radps);
}

}  // namespace
}  // namespace castor
