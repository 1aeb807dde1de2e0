// Tests plugin/src/hydro/hull_damping.cpp: linear + quadratic damping in every axis.
#include "castor/hydro/hull_damping.hpp"

#include <gtest/gtest.h>

using namespace castor;
using namespace castor::hydro;

TEST(HullDamping, DissipatesInEveryAxis) {
  HullDamping d;
  d.linear << 0.3, 1.1, 0.9, 0.12, 0.15, 0.17;
  d.quadratic << 4.0, 13.0, 21.0, 0.004, 0.007, 0.006;
  Vec6 nu;
  nu << 0.21, -0.13, 0.08, -0.4, 0.27, 0.19;
  const Vec6 tau = hullDampingWrench(d, nu);
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT(tau[i] * nu[i], 0.0) << "axis " << i;
    EXPECT_NEAR(tau[i], -(d.linear[i] + d.quadratic[i] * std::abs(nu[i])) * nu[i], 1e-15);
  }
  EXPECT_LT(tau.dot(nu), 0.0);  // power is always removed
}

TEST(HullDamping, ZeroAtRest) {
  HullDamping d;
  d.linear.setConstant(0.7);
  d.quadratic.setConstant(3.0);
  EXPECT_EQ(hullDampingWrench(d, Vec6::Zero()), Vec6::Zero());
}
