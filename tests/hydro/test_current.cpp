// Tests plugin/src/hydro/current.cpp: constant and gusting uniform current.
#include "castor/hydro/current.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor;
using namespace castor::hydro;

TEST(Current, SteadyCurrentHasNoAcceleration) {
  Current c;
  c.mean_W = Vec3(0.12, -0.05, 0.0);
  EXPECT_TRUE(c.isSteady());
  EXPECT_EQ(c.velocity_W(3.7), c.mean_W);
  EXPECT_EQ(c.acceleration_W(3.7), Vec3::Zero());
}

TEST(Current, GustAccelerationIsTheDerivativeOfVelocity) {
  Current c;
  c.mean_W = Vec3(0.1, 0.0, 0.0);
  c.amplitude_W = Vec3(0.04, 0.02, -0.01);
  c.frequency_hz = 0.37;
  c.phase_rad = 0.6;
  const double t = 2.3, h = 1e-6;
  const Vec3 numeric = (c.velocity_W(t + h) - c.velocity_W(t - h)) / (2 * h);
  EXPECT_TRUE(numeric.isApprox(c.acceleration_W(t), 1e-7));
}

TEST(Current, PulseRisesHoldsAndFallsSmoothly) {
  castor::hydro::Current c;
  c.pulse_W = castor::Vec3(0.0, 0.3, 0.2);
  c.pulse_start_s = 2.0;
  c.pulse_duration_s = 3.0;
  c.pulse_rise_s = 0.5;
  EXPECT_FALSE(c.isSteady());
  EXPECT_EQ(c.velocity_W(1.9), castor::Vec3::Zero());
  EXPECT_EQ(c.velocity_W(5.1), castor::Vec3::Zero());
  EXPECT_NEAR((c.velocity_W(3.5) - c.pulse_W).norm(), 0.0, 1e-15);
  EXPECT_NEAR(c.velocity_W(2.25).y(), 0.15, 1e-12);  // half way up the rise
  const double h = 1e-6;
  for (double t : {2.1, 2.4, 3.0, 4.6, 4.9})
    EXPECT_NEAR(((c.velocity_W(t + h) - c.velocity_W(t - h)) / (2 * h) - c.acceleration_W(t)).norm(), 0.0, 1e-6) << t;
}
