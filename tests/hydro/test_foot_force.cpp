// Tests plugin/src/hydro/foot_force.cpp: the quasi-steady webbed-foot lift and drag (3-20).
#include "castor/hydro/foot_force.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor;
using namespace castor::hydro;

namespace {

constexpr double kRho = 998.2;  // general values, not round numbers
constexpr double kArea = 0.0037;
const Vec3 kNormal = Vec3(0.8, -0.36, 0.48).normalized();

double tol(double x) { return 1e-12 * std::max(1.0, std::abs(x)); }

}  // namespace

TEST(PlateForce, DragOpposesRelativeVelocity) {
  const CoefficientLaw law;  // flat plate
  for (const Vec3 v : {Vec3(0.31, -0.12, 0.07), Vec3(-0.5, 0.2, 0.9), Vec3(0.01, 0.02, -0.03)}) {
    const PlateForce f = plateForce(v, kNormal, kArea, kRho, law);
    EXPECT_LT(f.drag_N.dot(v), 0.0);
    EXPECT_NEAR(f.drag_N.normalized().dot(v.normalized()), -1.0, 1e-12);
  }
}

TEST(PlateForce, LiftIsPerpendicularToRelativeVelocityAndInPlaneOfNormal) {
  const CoefficientLaw law;
  const Vec3 v(0.31, -0.12, 0.07);
  const PlateForce f = plateForce(v, kNormal, kArea, kRho, law);
  ASSERT_GT(f.lift_N.norm(), 0.0);
  EXPECT_NEAR(f.lift_N.dot(v), 0.0, 1e-12 * f.lift_N.norm() * v.norm());
  // In the plane spanned by v and n: perpendicular to v x n.
  EXPECT_NEAR(f.lift_N.dot(v.cross(kNormal)), 0.0, 1e-12);
}

TEST(PlateForce, VanishesAtZeroSpeedAndScalesWithSquareOfSpeed) {
  const CoefficientLaw law;
  const PlateForce zero = plateForce(Vec3::Zero(), kNormal, kArea, kRho, law);
  EXPECT_EQ(zero.drag_N, Vec3::Zero());
  EXPECT_EQ(zero.lift_N, Vec3::Zero());
  const Vec3 v(0.23, 0.11, -0.05);
  const PlateForce f1 = plateForce(v, kNormal, kArea, kRho, law);
  const PlateForce f3 = plateForce(2.7 * v, kNormal, kArea, kRho, law);
  EXPECT_TRUE(f3.drag_N.isApprox(2.7 * 2.7 * f1.drag_N, 1e-12));
  EXPECT_TRUE(f3.lift_N.isApprox(2.7 * 2.7 * f1.lift_N, 1e-12));
  EXPECT_NEAR(f3.alpha_rad(), f1.alpha_rad(), 1e-14);
}

TEST(PlateForce, FlatPlateBroadsideHasOnlyDragWithCoefficientTwo) {
  const CoefficientLaw law;
  const double speed = 0.43;
  const PlateForce f = plateForce(-speed * kNormal, kNormal, kArea, kRho, law);
  EXPECT_NEAR(f.alpha_rad(), M_PI / 2, 1e-7);
  EXPECT_NEAR(f.drag_N.norm(), 0.5 * kRho * 2.0 * kArea * speed * speed, tol(1.0));
  EXPECT_LT(f.lift_N.norm(), 1e-6);
}

TEST(PlateForce, FlatPlateResultantIsNormalToThePlate) {
  // C_D = 2 sin^2 a, C_L = 2 sin a cos a: the sum has C_N = 2 sin a along the normal,
  // -rho A |v| (n.v) n.
  const CoefficientLaw law;
  const Vec3 v(0.27, -0.31, 0.19);
  const PlateForce f = plateForce(v, kNormal, kArea, kRho, law);
  const double nv = kNormal.dot(v);
  const Vec3 expected = -kRho * kArea * v.norm() * nv * kNormal;
  EXPECT_TRUE((f.drag_N + f.lift_N).isApprox(expected, 1e-12));
}

TEST(PlateForce, EdgeOnPlateFeelsNoForce) {
  const CoefficientLaw law;
  const Vec3 in_plane = kNormal.cross(Vec3::UnitZ()).normalized() * 0.6;
  const PlateForce f = plateForce(in_plane, kNormal, kArea, kRho, law);
  EXPECT_NEAR(f.alpha_rad(), 0.0, 1e-12);
  EXPECT_LT((f.drag_N + f.lift_N).norm(), 1e-12);
}

TEST(PlateForce, NormalSignDoesNotMatter) {
  const CoefficientLaw law;
  const Vec3 v(0.21, 0.05, -0.4);
  const PlateForce a = plateForce(v, kNormal, kArea, kRho, law);
  const PlateForce b = plateForce(v, -kNormal, kArea, kRho, law);
  EXPECT_TRUE(a.drag_N.isApprox(b.drag_N, 1e-14));
  EXPECT_TRUE(a.lift_N.isApprox(b.lift_N, 1e-14));
}

TEST(FootLoad, CurrentShiftsRelativeVelocity) {
  // A still foot in a current c feels what a foot moving at -c in still water feels.
  const CoefficientLaw law;
  FootGeometry g;
  g.centre_L = Vec3(0.01, -0.02, -0.04);
  g.normal_L = Vec3::UnitX();
  g.axis_L = -Vec3::UnitZ();
  RigidState still;
  still.R_WL = Eigen::AngleAxisd(0.4, Vec3(0.2, 1.0, -0.3).normalized()).toRotationMatrix();
  const Vec3 c(0.33, -0.08, 0.12);
  RigidState moving = still;
  moving.v_W = -c;
  const FootLoad in_current = footLoad(g, still, c, kArea, kRho, law);
  const FootLoad in_still = footLoad(g, moving, Vec3::Zero(), kArea, kRho, law);
  EXPECT_TRUE(in_current.wrench_W.force_N.isApprox(in_still.wrench_W.force_N, 1e-12));
  EXPECT_GT(in_current.wrench_W.force_N.norm(), 0.0);
}

TEST(FootLoad, OneElementActsAtTheCentre) {
  const CoefficientLaw law;
  FootGeometry g;
  g.centre_L = Vec3(0.003, 0.0, -0.041);
  RigidState s;
  s.v_W = Vec3(-0.3, 0.05, 0.1);
  const FootLoad load = footLoad(g, s, Vec3::Zero(), kArea, kRho, law);
  EXPECT_TRUE(load.wrench_W.moment_Nm.isApprox(g.centre_L.cross(load.wrench_W.force_N), 1e-12));
}

TEST(FootLoad, BladeElementsAgreeWithOneElementInPureTranslation) {
  // Without rotation every element has the same velocity: N elements of A/N sum to one of A.
  const CoefficientLaw law;
  FootGeometry g;
  g.centre_L = Vec3(0.0, 0.0, -0.04);
  RigidState s;
  s.R_WL = Eigen::AngleAxisd(0.3, Vec3::UnitY()).toRotationMatrix();
  s.v_W = Vec3(-0.27, 0.03, 0.11);
  const FootLoad one = footLoad(g, s, Vec3::Zero(), kArea, kRho, law);
  g.blade_elements = 7;
  const FootLoad seven = footLoad(g, s, Vec3::Zero(), kArea, kRho, law);
  EXPECT_TRUE(seven.wrench_W.force_N.isApprox(one.wrench_W.force_N, 1e-12));
  EXPECT_TRUE(seven.wrench_W.moment_Nm.isApprox(one.wrench_W.moment_Nm, 1e-12));
}

TEST(FootLoad, BladeElementsConvergeUnderRotation) {
  // Rotating about the ankle, the outer part of the foot moves faster: the force grows with N
  // towards the integral and converges (second order in 1/N for the midpoint rule).
  const CoefficientLaw law;
  FootGeometry g;
  g.centre_L = Vec3(0.0, 0.0, -0.04);
  g.length_m = 0.08;
  RigidState s;
  s.omega_W = Vec3(0.0, 3.1, 0.0);  // rad/s about the ankle (origin)
  auto force = [&](int n) {
    g.blade_elements = n;
    return footLoad(g, s, Vec3::Zero(), kArea, kRho, law).wrench_W.force_N.norm();
  };
  // Exact: int rho (omega r)^2 w dr over r in [0, L], w = A/L, for a plate facing its motion.
  const double L = g.length_m, w = 3.1;
  const double exact = kRho * (kArea / L) * w * w * L * L * L / 3.0;
  EXPECT_GT(force(32), force(1));
  EXPECT_NEAR(force(64), exact, 1e-3 * exact);
  const double e8 = std::abs(force(8) - exact), e16 = std::abs(force(16) - exact);
  EXPECT_NEAR(e8 / e16, 4.0, 0.2);
}
