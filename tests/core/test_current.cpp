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
