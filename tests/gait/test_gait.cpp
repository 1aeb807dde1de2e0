// Tests plugin/src/gait/gait.cpp: analytic joint trajectories and the web schedule.
#include "castor/gait/gait.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace castor::gait;

namespace {

GaitParams params(GaitType type, double d = 0.43) {
  GaitParams p;
  p.type = type;
  p.frequency_hz = 1.17;
  p.power_stroke_fraction = d;
  p.ramp_cycles = 1.3;
  p.leg_phase_offset_rad = 0.9;
  return p;
}

std::vector<JointMotion> joints() {
  return {{0.1, 0.52, 0.0, 0}, {0.3, 0.41, 0.7, 0}, {0.1, 0.52, 0.0, 1}, {-0.2, 0.0, 0.0, -1}};
}

}  // namespace

TEST(Gait, RatesAndAccelerationsAreDerivativesOfAngles) {
  const Gait g(params(GaitType::alternate), joints());
  const double h = 1e-6;
  for (std::size_t j = 0; j < 3; ++j)
    for (double t : {0.3, 1.0, 2.71, 5.5}) {
      const JointTarget a = g.joint(j, t - h), b = g.joint(j, t), c = g.joint(j, t + h);
      EXPECT_NEAR((c.q_rad - a.q_rad) / (2 * h), b.qd_radps, 1e-6 * std::max(1.0, std::abs(b.qd_radps)));
      EXPECT_NEAR((c.qd_radps - a.qd_radps) / (2 * h), b.qdd_radps2, 1e-5 * std::max(1.0, std::abs(b.qdd_radps2)));
    }
}

TEST(Gait, StartsAtRestAtTheOffsetsAndReachesFullAmplitude) {
  const Gait g(params(GaitType::alternate), joints());
  for (std::size_t j = 0; j < 4; ++j) {
    const JointTarget t0 = g.joint(j, 0.0);
    EXPECT_DOUBLE_EQ(t0.q_rad, joints()[j].offset_rad);
    EXPECT_EQ(t0.qd_radps, 0.0);
  }
  double lo = 1e9, hi = -1e9;
  for (double t = 3.0; t < 5.0; t += 1e-3) {
    lo = std::min(lo, g.joint(0, t).q_rad);
    hi = std::max(hi, g.joint(0, t).q_rad);
  }
  EXPECT_NEAR(hi - lo, 2 * 0.52, 1e-5);
}

TEST(Gait, PowerStrokeTakesTheGivenFractionOfTheCycle) {
  for (double d : {0.35, 0.43, 0.5, 0.62}) {
    const Gait g(params(GaitType::synchronous, d), joints());
    // Leg 0's hip has lag 0: it rises (power stroke) from its minimum to its maximum.
    const double T = 1.0 / 1.17;
    double t_min = 0, t_max = 0, q_min = 1e9, q_max = -1e9;
    for (double t = 5 * T; t < 6 * T; t += T / 20000) {
      const double q = g.joint(0, t).q_rad;
      if (q < q_min) q_min = q, t_min = t;
      if (q > q_max) q_max = q, t_max = t;
    }
    double rise = std::fmod(t_max - t_min + T, T) / T;
    EXPECT_NEAR(rise, d, 1e-3) << "d = " << d;
  }
}

TEST(Gait, AlternateLegsAreHalfACycleApartAndSynchronousInPhase) {
  const double T = 1.0 / 1.17;
  const Gait alt(params(GaitType::alternate), joints());
  const Gait syn(params(GaitType::synchronous), joints());
  for (double t : {3.1, 4.4}) {
    EXPECT_NEAR(alt.joint(2, t).q_rad, alt.joint(0, t + T / 2).q_rad, 1e-12);
    EXPECT_NEAR(syn.joint(2, t).q_rad, syn.joint(0, t).q_rad, 1e-12);
  }
  const Gait off(params(GaitType::phase_offset), joints());
  EXPECT_NEAR(off.joint(2, 4.0).q_rad, off.joint(0, 4.0 - 0.9 / (2 * M_PI * 1.17)).q_rad, 1e-12);
}

TEST(Gait, HeldJointsAndGaitNoneStayAtOffsets) {
  const Gait g(params(GaitType::alternate), joints());
  EXPECT_DOUBLE_EQ(g.joint(3, 2.2).q_rad, -0.2);
  const Gait none(params(GaitType::none), joints());
  EXPECT_DOUBLE_EQ(none.joint(0, 2.2).q_rad, 0.1);
  EXPECT_EQ(none.joint(0, 2.2).qd_radps, 0.0);
}

TEST(Gait, WebExtendsInThePowerStrokeAndSwitchesSmoothly) {
  const Gait g(params(GaitType::synchronous, 0.45), joints());
  const double T = 1.0 / 1.17;
  EXPECT_NEAR(g.webExtension(0, 10 * T + 0.2 * T), 1.0, 1e-12);
  EXPECT_NEAR(g.webExtension(0, 10 * T + 0.7 * T), 0.0, 1e-12);
  EXPECT_NEAR(g.webExtension(0, 10 * T + 0.45 * T), 0.5, 1e-12);
  // No jumps: the largest change between samples 1e-4 cycles apart is tiny.
  double max_step = 0.0, prev = g.webExtension(0, 0.0);
  for (double t = 0.0; t < 3 * T; t += 1e-4 * T) {
    const double s = g.webExtension(0, t);
    max_step = std::max(max_step, std::abs(s - prev));
    prev = s;
  }
  EXPECT_LT(max_step, 0.01);
  EXPECT_DOUBLE_EQ(webArea(0.0016, 0.0048, 0.5), 0.0032);
}

TEST(Gait, WebRateIsTheDerivativeOfTheExtensionAndAreaRateFollows) {
  const Gait g(params(GaitType::alternate, 0.45), joints());
  const double T = 1.0 / 1.17, h = 1e-7;
  double largest = 0.0, area_error = 0.0;
  for (int leg : {0, 1})
    for (double t = 0.0; t < 2 * T; t += 1e-3 * T) {
      const WebExtension e = g.web(leg, t);
      EXPECT_EQ(e.value, g.webExtension(leg, t));
      const double fd = (g.webExtension(leg, t + h) - g.webExtension(leg, t - h)) / (2.0 * h);
      EXPECT_NEAR(e.rate_ps, fd, 1e-5 * std::max(1.0, std::abs(fd))) << "leg " << leg << ", t = " << t;
      largest = std::max(largest, std::abs(e.rate_ps));
      const double a_fd =
          (webArea(0.0016, 0.0048, g.webExtension(leg, t + h)) - webArea(0.0016, 0.0048, g.webExtension(leg, t - h))) / (2.0 * h);
      area_error = std::max(area_error, std::abs(webAreaRate(0.0016, 0.0048, e.rate_ps) - a_fd));
    }
  // The quintic smootherstep's steepest slope, 15/8 over the switch's width of 0.05 cycles.
  EXPECT_NEAR(largest, 1.875 / (0.05 * T), 0.01 / (0.05 * T));
  EXPECT_LT(area_error, 1e-8);
  // A phase shift that changes at a rate changes the web's rate with it.
  const WebExtension shifted = g.web(0, 0.43 * T, 0.2, 0.9);  // inside the contraction
  const WebExtension plain = g.web(0, 0.43 * T, 0.2, 0.0);
  EXPECT_LT(plain.rate_ps, -1.0);
  EXPECT_NEAR(shifted.rate_ps, plain.rate_ps * (2.0 * M_PI * 1.17 + 0.9) / (2.0 * M_PI * 1.17),
              1e-12 * std::max(1.0, std::abs(plain.rate_ps)));
  const Gait none(params(GaitType::none), joints());
  EXPECT_EQ(none.web(0, 0.4).value, 1.0);
  EXPECT_EQ(none.web(0, 0.4).rate_ps, 0.0);
}

TEST(Gait, PowerStrokeFractionRangeIsWhereTheWarpIsMonotone) {
  EXPECT_GT(minPowerStrokeFraction(), 0.25);
  EXPECT_LT(minPowerStrokeFraction(), 0.35);
  EXPECT_NEAR(minPowerStrokeFraction() + maxPowerStrokeFraction(), 1.0, 1e-12);
}

TEST(Gait, PerLegPhasesShiftEachLegInTime) {
  // Four legs with their own phases: each leg's joints and web follow the same stroke as a leg of
  // phase 0, advanced by phase_k / (2 pi f) (after the ramp, which is shared by all legs).
  GaitParams p = params(GaitType::per_leg);
  p.ramp_cycles = 0.0;
  p.leg_phase_rad = {0.35, -1.9, 2.6, 4.1};
  GaitParams still = p;
  still.leg_phase_rad = {0.0, 0.0, 0.0, 0.0};
  std::vector<JointMotion> js;
  for (int k = 0; k < 4; ++k) {
    js.push_back({0.1 * k, 0.45 + 0.05 * k, 0.0, k});  // a hip
    js.push_back({-0.2, 0.3, 0.8, k});                 // a lagging joint
  }
  const Gait g(p, js), g0(still, js);
  ASSERT_EQ(g.numLegs(), 4u);
  const double w = 2.0 * M_PI * p.frequency_hz;
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(g.legPhase(k), p.leg_phase_rad[static_cast<std::size_t>(k)]);
    const double dt = p.leg_phase_rad[static_cast<std::size_t>(k)] / w;
    for (double t : {0.4, 1.37, 2.9}) {
      for (std::size_t j = 2 * static_cast<std::size_t>(k); j < 2 * static_cast<std::size_t>(k) + 2; ++j) {
        const JointTarget a = g.joint(j, t), b = g0.joint(j, t + dt);
        EXPECT_NEAR(a.q_rad, b.q_rad, 1e-12);
        EXPECT_NEAR(a.qd_radps, b.qd_radps, 1e-10);
        EXPECT_NEAR(a.qdd_radps2, b.qdd_radps2, 1e-8);
      }
      EXPECT_NEAR(g.webExtension(k, t), g0.webExtension(k, t + dt), 1e-9);
    }
  }
  // The phases matter: each hip is away from where a phase of 0 would put it.
  for (std::size_t j = 0; j < js.size(); j += 2) EXPECT_GT(std::abs(g.joint(j, 1.0).q_rad - g0.joint(j, 1.0).q_rad), 0.05) << j;
}

TEST(Gait, TwoLegTypesKeepTheirPhasesAndPerLegTheGivenOnes) {
  // The two-leg types phase legs 0 and 1 as before, whatever leg_phase_rad holds.
  EXPECT_EQ(Gait(params(GaitType::alternate), joints()).numLegs(), 2u);
  EXPECT_DOUBLE_EQ(Gait(params(GaitType::alternate), joints()).legPhase(1), M_PI);
  EXPECT_DOUBLE_EQ(Gait(params(GaitType::synchronous), joints()).legPhase(1), 0.0);
  EXPECT_DOUBLE_EQ(Gait(params(GaitType::phase_offset), joints()).legPhase(1), -0.9);
  // Per-leg phases of two legs set to alternate's give alternate's targets.
  GaitParams two = params(GaitType::per_leg);
  two.leg_phase_rad = {0.0, M_PI};
  const Gait per(two, joints()), alt(params(GaitType::alternate), joints());
  for (std::size_t j = 0; j < 4; ++j)
    for (double t : {0.2, 1.9, 3.3}) EXPECT_NEAR(per.joint(j, t).q_rad, alt.joint(j, t).q_rad, 1e-12);
}

TEST(Gait, AJointOnALegTheGaitDoesNotHaveIsRejected) {
  GaitParams p = params(GaitType::per_leg);
  p.leg_phase_rad = {0.1, 0.2, 0.3};
  EXPECT_THROW(Gait(p, {{0.0, 0.3, 0.0, 3}}), std::invalid_argument);
  EXPECT_NO_THROW(Gait(p, {{0.0, 0.3, 0.0, 2}}));
  EXPECT_THROW(Gait(params(GaitType::alternate), {{0.0, 0.3, 0.0, 2}}), std::invalid_argument);
}
