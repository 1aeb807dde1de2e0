// Tests plugin/include/castor/hydro/body_load.hpp: hullLoad_B, the hull's wrench the plugin,
// ExternalLoads and the body-frame evaluation share, against its parts.
#include "castor/hydro/body_load.hpp"

#include <gtest/gtest.h>

using namespace castor;
using namespace castor::hydro;

namespace {

HullLoadParams hull() {
  HullLoadParams p;
  p.cfd_and_damping = true;
  p.body.damping.linear << 0.4, 0.9, 1.1, 0.01, 0.02, 0.015;
  p.body.damping.quadratic << 2.0, 6.0, 7.0, 0.001, 0.003, 0.002;
  p.body.r_cop_B = Vec3(0.03, 0.0, -0.004);
  p.munk_moment = true;
  p.added_mass_trans_kg = Vec3(0.89, 1.59, 3.77);
  p.tow_force_B = Vec3(0.2, -0.05, 0.01);
  p.accelerating_current = true;
  p.rho_kgm3 = 998.2;
  p.volume_m3 = 0.0021;
  return p;
}

const Vec3 kV(0.31, -0.07, 0.12), kW(0.23, -0.41, 0.17), kAc(0.05, -0.2, 0.01);

}  // namespace

TEST(HullLoad, IsTheSumOfItsParts) {
  const HullLoadParams p = hull();
  Vec6 nu;
  nu << kV, kW;
  const BodyHydroLoad body = bodyHydroLoad(p.body, nu);
  const Wrench munk = munkWrench_B(p.added_mass_trans_kg, kV, kW);
  const Vec3 push = fluidAccelerationForce_B(p.rho_kgm3, p.volume_m3, p.added_mass_trans_kg, kAc);
  const BodyHydroLoad got = hullLoad_B(p, kV, kW, kAc);
  EXPECT_LT((got.wrench_B.force_N - (body.wrench_B.force_N + munk.force_N + p.tow_force_B + push)).norm(), 1e-15);
  EXPECT_LT((got.wrench_B.moment_Nm - (body.wrench_B.moment_Nm + munk.moment_Nm)).norm(), 1e-15);
  EXPECT_EQ(got.extrapolated, body.extrapolated);
}

TEST(HullLoad, SwitchedOffPartsAreLeftOut) {
  HullLoadParams p = hull();
  p.cfd_and_damping = false;
  p.munk_moment = false;
  p.accelerating_current = false;
  const BodyHydroLoad got = hullLoad_B(p, kV, kW, kAc);
  EXPECT_EQ(got.wrench_B.force_N, p.tow_force_B);
  EXPECT_EQ(got.wrench_B.moment_Nm, Vec3::Zero());
  EXPECT_FALSE(got.extrapolated);
}

TEST(HullLoad, ReportsTheCfdFitUsedPastItsSpeed) {
  const HullLoadParams p = hull();
  EXPECT_TRUE(hullLoad_B(p, Vec3(2.0 * p.body.cfd.max_speed_mps, 0, 0), Vec3::Zero(), Vec3::Zero()).extrapolated);
  EXPECT_FALSE(hullLoad_B(p, kV, kW, kAc).extrapolated);
}
