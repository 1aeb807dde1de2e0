// Tests plugin/src/hydro/added_mass.cpp: the stable split of the added mass.
#include "castor/hydro/added_mass.hpp"

#include <gtest/gtest.h>

using namespace castor;
using namespace castor::hydro;

TEST(AddedMass, SplitFoldsTheIsotropicPartAndKeepsTheRest) {
  Vec6 ma;
  ma << 0.89, 1.59, 3.77, 0.0017, 0.0067, 0.0011;
  const AddedMassSplit s = splitAddedMass(ma);
  EXPECT_DOUBLE_EQ(s.folded_mass_kg, 0.89);
  EXPECT_TRUE((s.residual_mass_kg + Vec3::Constant(s.folded_mass_kg)).isApprox(ma.head<3>(), 1e-15));
  EXPECT_TRUE(s.folded_inertia_kgm2.isApprox(ma.tail<3>(), 1e-15));
  EXPECT_GE(s.residual_mass_kg.minCoeff(), 0.0);
}

TEST(AddedMass, TotalForceIsMaTimesRelativeAcceleration) {
  // -M_fold a (in the inertia) + residual force + M_A a_c part = M_A (a_c - a) + rho V a_c.
  Vec6 ma;
  ma << 0.5, 1.3, 2.2, 0.0, 0.0, 0.0;
  const AddedMassSplit s = splitAddedMass(ma);
  const Vec3 a(0.3, -0.2, 0.11), ac(0.05, 0.02, -0.07);
  const double rho = 1000.0, V = 0.0021;
  const Vec3 total = -s.folded_mass_kg * a + residualAddedMassForce_B(s, a) + fluidAccelerationForce_B(rho, V, ma.head<3>(), ac);
  const Vec3 expected = (ma.head<3>().array() * (ac - a).array()).matrix() + rho * V * ac;
  EXPECT_TRUE(total.isApprox(expected, 1e-12));
}
