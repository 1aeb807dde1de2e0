// Tests plugin/src/control/gait_modulation.cpp: bounds, slew rates and C2 joint targets across
// command steps (docs/physics.md §4.9).
#include "castor/control/gait_modulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace castor;
using namespace castor::control;

namespace {

gait::Gait makeGait() {
  gait::GaitParams p;
  p.type = gait::GaitType::alternate;
  p.frequency_hz = 1.0;
  p.power_stroke_fraction = 0.43;
  p.ramp_cycles = 1.0;
  return gait::Gait(p, {{0.1, 0.52, 0.0, 0}, {0.3, 0.41, 0.7, 0}, {0.1, 0.52, 0.0, 1}, {0.3, 0.41, 0.7, 1}});
}

const std::vector<char> kHip = {1, 0, 1, 0};

GaitModulation bigStep() {
  GaitModulation m;
  m.amplitude_scale = {1.4, 0.6};
  m.hip_bias_rad = {0.3, -0.2};
  m.phase_offset_rad = 0.8;
  m.frequency_hz = 1.3;
  return m;
}

}  // namespace

TEST(GaitModulation, IdentityStateGivesTheGaitBitForBit) {
  const gait::Gait g = makeGait();
  ModulationFilter f(ModulationLimits{}, 1.0);
  for (int i = 0; i < 100; ++i) f.step(1e-3);
  ASSERT_TRUE(f.state().isIdentity(1.0));
  for (std::size_t j = 0; j < 4; ++j)
    for (double t : {0.05, 0.7, 1.9, 3.3}) {
      const gait::JointTarget a = g.joint(j, t), b = modulatedJoint(g, j, t, f.state(), kHip[j]);
      EXPECT_EQ(a.q_rad, b.q_rad);
      EXPECT_EQ(a.qd_radps, b.qd_radps);
      EXPECT_EQ(a.qdd_radps2, b.qdd_radps2);
    }
  EXPECT_EQ(g.webExtension(1, 0.37), modulatedWebExtension(g, 1, 0.37, f.state()));
}

TEST(GaitModulation, BoundsAndRateLimitsHold) {
  ModulationLimits l;
  ModulationFilter f(l, 1.0);
  GaitModulation wild;
  wild.amplitude_scale = {9.0, -3.0};
  wild.hip_bias_rad = {2.0, -2.0};
  wild.phase_offset_rad = 5.0;
  wild.frequency_hz = 40.0;
  const double dt = 1e-3;
  ModulationState prev = f.state();
  for (int i = 0; i < 20000; ++i) {
    // Alternate the command every 0.5 s between the wild one and its mirror.
    GaitModulation c = wild;
    if ((i / 500) % 2) {
      c.amplitude_scale = {-3.0, 9.0};
      c.hip_bias_rad = {-2.0, 2.0};
      c.phase_offset_rad = -5.0;
      c.frequency_hz = 0.01;
    }
    f.command(c);
    f.step(dt);
    const ModulationState& s = f.state();
    const double tol = 1e-9;
    for (std::size_t k = 0; k < s.amplitude_scale.size(); ++k) {
      EXPECT_GE(s.amplitude_scale[k].v, l.amplitude_scale_min - tol);
      EXPECT_LE(s.amplitude_scale[k].v, l.amplitude_scale_max + tol);
      EXPECT_LE(std::abs(s.amplitude_scale[k].d), l.amplitude_scale_rate_per_s * (1 + 1e-6));
      EXPECT_GE(s.hip_bias_rad[k].v, l.hip_bias_min_rad - tol);
      EXPECT_LE(s.hip_bias_rad[k].v, l.hip_bias_max_rad + tol);
      EXPECT_LE(std::abs(s.hip_bias_rad[k].d), l.hip_bias_rate_radps * (1 + 1e-6));
      EXPECT_LE(std::abs(f.slewed().hip_bias_rad[k] - (i ? 0.0 : 0.0)), l.hip_bias_max_rad + tol);
    }
    EXPECT_GE(s.phase_offset_rad.v, l.phase_offset_min_rad - tol);
    EXPECT_LE(s.phase_offset_rad.v, l.phase_offset_max_rad + tol);
    EXPECT_LE(std::abs(s.phase_offset_rad.d), l.phase_offset_rate_radps * (1 + 1e-6));
    EXPECT_GE(s.frequency_hz.v, l.frequency_min_hz - tol);
    EXPECT_LE(s.frequency_hz.v, l.frequency_max_hz + tol);
    EXPECT_LE(std::abs(s.frequency_hz.d), l.frequency_rate_hzps * (1 + 1e-6));
    prev = s;
  }
  EXPECT_EQ(f.commanded().amplitude_scale[0], l.amplitude_scale_min);
  EXPECT_EQ(f.commanded().frequency_hz, l.frequency_min_hz);
}

// Across a step of every command, q, qd and qdd of the targets change per step by an amount that
// shrinks with dt (continuity), and qd and qdd are the derivatives of q and qd.
TEST(GaitModulation, JointTargetsStayC2AcrossACommandStep) {
  const gait::Gait g = makeGait();
  auto maxJumps = [&](double dt, std::array<double, 3>& jump, double& deriv_err, bool with_step = true) {
    ModulationFilter f(ModulationLimits{}, 1.0);
    jump = {0, 0, 0};
    deriv_err = 0.0;
    double t = 0.0;
    std::vector<gait::JointTarget> prev(4);
    for (std::size_t j = 0; j < 4; ++j) prev[j] = modulatedJoint(g, j, t, f.state(), kHip[j]);
    const auto n = static_cast<int>(std::lround(4.0 / dt));
    for (int i = 0; i < n; ++i) {
      if (with_step && i == static_cast<int>(std::lround(2.0 / dt))) f.command(bigStep());  // the step, after the ramp
      f.step(dt);
      t += dt;
      for (std::size_t j = 0; j < 4; ++j) {
        const gait::JointTarget c = modulatedJoint(g, j, t, f.state(), kHip[j]);
        if (t > 1.9) {
          jump[0] = std::max(jump[0], std::abs(c.q_rad - prev[j].q_rad));
          jump[1] = std::max(jump[1], std::abs(c.qd_radps - prev[j].qd_radps));
          jump[2] = std::max(jump[2], std::abs(c.qdd_radps2 - prev[j].qdd_radps2));
          // Finite differences against the analytic rates (first order in dt).
          deriv_err = std::max(deriv_err, std::abs((c.q_rad - prev[j].q_rad) / dt - 0.5 * (c.qd_radps + prev[j].qd_radps)));
        }
        prev[j] = c;
      }
    }
  };
  std::array<double, 3> j1, j2;
  double e1, e2;
  maxJumps(1e-3, j1, e1);
  maxJumps(0.5e-3, j2, e2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(j2[k], 0.6 * j1[k]) << "derivative " << k << " does not shrink with dt: not continuous";
    EXPECT_GT(j1[k], 0.0);
  }
  // The command step adds no jump of its own: per step, the targets change no more than the gait's
  // own smooth motion does at the commanded amplitude (1.4x) and frequency (1.3x): the k-th
  // derivative's change per step scales as a f^(k+1); 20 % margin.
  std::array<double, 3> base;
  double e_base;
  maxJumps(1e-3, base, e_base, false);
  for (int k = 0; k < 3; ++k) EXPECT_LT(j1[k], 1.2 * 1.4 * std::pow(1.3, k + 1) * base[k]) << "derivative " << k;
  // The filter's semi-implicit Euler step makes the rates consistent with the angles to O(dt)
  // only (at 1 ms about 1e-3 rad/s against rates of several rad/s), converging with dt.
  EXPECT_LT(e1, 5e-3);
  EXPECT_LT(e2, 0.6 * e1);
}

TEST(GaitModulation, ExtrapolationWithinAStepMatchesTheNextState) {
  ModulationFilter f(ModulationLimits{}, 1.0);
  f.command(bigStep());
  for (int i = 0; i < 300; ++i) f.step(1e-3);
  const ModulationState s0 = f.state();
  f.step(1e-3);
  const ModulationState mid = s0.at(1e-3);
  EXPECT_NEAR(mid.amplitude_scale[0].v, f.state().amplitude_scale[0].v, 1e-6);
  EXPECT_NEAR(mid.extra_phase_rad.v, f.state().extra_phase_rad.v, 1e-6);
}

TEST(GaitModulation, FrequencyChangesThePhaseRate) {
  const gait::Gait g = makeGait();
  ModulationFilter f(ModulationLimits{}, 1.0);
  GaitModulation m;
  m.frequency_hz = 1.25;
  f.command(m);
  for (int i = 0; i < 10000; ++i) f.step(1e-3);
  EXPECT_NEAR(f.state().frequency_hz.v, 1.25, 1e-9);
  EXPECT_NEAR(f.state().extra_phase_rad.d, 2 * M_PI * 0.25, 1e-9);
}

TEST(GaitModulation, EveryLegOfAFourLegGaitHasItsOwnChannels) {
  gait::GaitParams p;
  p.type = gait::GaitType::per_leg;
  p.frequency_hz = 1.1;
  p.power_stroke_fraction = 0.47;
  p.ramp_cycles = 0.0;
  p.leg_phase_rad = {0.3, 2.1, -1.2, 3.9};
  const gait::Gait g(p, {{0.1, 0.5, 0.0, 0}, {0.2, 0.4, 0.0, 1}, {-0.1, 0.45, 0.0, 2}, {0.05, 0.35, 0.0, 3}});
  const std::vector<char> hip = {1, 1, 1, 1};
  ModulationFilter f(ModulationLimits{}, p.frequency_hz, 4);
  // The identity of four legs is the gait bit for bit.
  EXPECT_TRUE(f.state().isIdentity(p.frequency_hz));
  // A command for two legs does not fit four.
  EXPECT_THROW(f.command(GaitModulation{}), std::invalid_argument);
  // Leg 2 alone is scaled and biased: only its joint moves off the gait.
  GaitModulation m = GaitModulation::identity(4);
  m.amplitude_scale[2] = 1.3;
  m.hip_bias_rad[2] = 0.2;
  f.command(m);
  for (int i = 0; i < 3000; ++i) f.step(1e-3);
  const double t = 2.37;
  for (std::size_t j = 0; j < 4; ++j) {
    const gait::JointTarget a = modulatedJoint(g, j, t, f.state(), hip[j]), b = g.joint(j, t);
    if (j == 2) {
      const double w = (b.q_rad - g.motion(j).offset_rad) / g.motion(j).amplitude_rad;  // the stroke's shape now
      EXPECT_NEAR(a.q_rad, g.motion(j).offset_rad + 0.2 + 1.3 * g.motion(j).amplitude_rad * w, 2e-3);
    } else {
      EXPECT_NEAR(a.q_rad, b.q_rad, 1e-12) << j;
    }
  }
  EXPECT_EQ(f.commanded().amplitude_scale.size(), 4u);
}
