// Tests plugin/src/core/euler.cpp: Z-Y-X Euler angles.
#include "castor/core/euler.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor;

TEST(Euler, RoundTrip) {
  const EulerZYX e{0.31, -0.47, 2.2};
  const EulerZYX back = eulerFromRotation(rotationFromEuler(e));
  EXPECT_NEAR(back.roll_rad, e.roll_rad, 1e-12);
  EXPECT_NEAR(back.pitch_rad, e.pitch_rad, 1e-12);
  EXPECT_NEAR(back.yaw_rad, e.yaw_rad, 1e-12);
}

TEST(Euler, PositivePitchPutsTheNoseDown) {
  // REP-103: x forward, z up; rotation about +y by a positive angle tips +x towards -z.
  const Vec3 nose = rotationFromEuler({0.0, 0.2, 0.0}) * Vec3::UnitX();
  EXPECT_LT(nose.z(), 0.0);
}

TEST(Euler, RatesMatchFiniteDifferences) {
  const EulerZYX e{0.2, 0.3, -0.4};
  const Vec3 w_B(0.11, -0.07, 0.23);
  const double h = 1e-7;
  const Mat3 R = rotationFromEuler(e);
  const Mat3 R2 = R * Eigen::AngleAxisd(w_B.norm() * h, w_B.normalized()).toRotationMatrix();
  const EulerZYX e2 = eulerFromRotation(R2);
  const Vec3 numeric((e2.roll_rad - e.roll_rad) / h, (e2.pitch_rad - e.pitch_rad) / h, (e2.yaw_rad - e.yaw_rad) / h);
  EXPECT_TRUE(numeric.isApprox(eulerRatesFromBodyRates(e, w_B), 1e-5));
}

TEST(Euler, UnwrapKeepsAnglesContinuous) {
  EXPECT_NEAR(unwrapNear(-3.1, 3.1), -3.1 + 2 * M_PI, 1e-15);
  EXPECT_NEAR(unwrapNear(0.2, 0.1), 0.2, 1e-15);
}
