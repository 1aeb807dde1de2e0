// Tests plugin/src/hydro/body_cfd_fit.cpp and body_load.cpp: the paper's CFD fit (3-29, 3-30).
#include "castor/hydro/body_cfd_fit.hpp"

#include <gtest/gtest.h>

#include "castor/hydro/body_load.hpp"

using namespace castor;
using namespace castor::hydro;

TEST(CfdFit, PaperValuesAtHalfAMetrePerSecond) {
  const CfdFit fit;  // the paper's coefficients are the defaults
  const CfdForce f = bodyCfdForce(fit, 0.5);
  EXPECT_NEAR(f.force_B.x(), -(11.2 * 0.25 + 0.2 * 0.5), 1e-12);  // drag opposes motion
  EXPECT_NEAR(f.force_B.z(), 12.6 * 0.25 - 0.5 * 0.5, 1e-12);     // along body +z
  EXPECT_EQ(f.force_B.y(), 0.0);
  EXPECT_FALSE(f.extrapolated);
}

TEST(CfdFit, MirroredForNegativeSpeed) {
  const CfdFit fit;
  for (double u : {0.07, 0.43, 0.91}) {
    const CfdForce fwd = bodyCfdForce(fit, u), back = bodyCfdForce(fit, -u);
    EXPECT_NEAR(back.force_B.x(), -fwd.force_B.x(), 1e-14);
    EXPECT_NEAR(back.force_B.z(), fwd.force_B.z(), 1e-14);
    EXPECT_GT(fwd.force_B.x() * -u, 0.0) << "drag must oppose the motion";
  }
}

TEST(CfdFit, ZeroAtRestAndFlagsExtrapolation) {
  const CfdFit fit;
  EXPECT_EQ(bodyCfdForce(fit, 0.0).force_B, Vec3::Zero());
  EXPECT_TRUE(bodyCfdForce(fit, 1.3).extrapolated);
  EXPECT_TRUE(bodyCfdForce(fit, -1.3).extrapolated);
}

TEST(BodyLoad, CentreOfPressureAddsTheMomentOfTheFit) {
  BodyHydroParams p;
  p.r_cop_B = Vec3(0.031, -0.004, 0.017);
  Vec6 nu;
  nu << 0.37, 0.0, 0.0, 0.0, 0.0, 0.0;
  const BodyHydroLoad load = bodyHydroLoad(p, nu);
  EXPECT_TRUE(load.wrench_B.moment_Nm.isApprox(p.r_cop_B.cross(load.cfd_force_B), 1e-12));
}
