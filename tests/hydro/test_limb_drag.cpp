// Tests plugin/include/castor/hydro/limb_drag.hpp: Morison cross-flow strip drag of a limb segment.
#include "castor/hydro/limb_drag.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor;
using namespace castor::hydro;

namespace {

constexpr double kRho = 998.2;
LimbSegment segment() {
  LimbSegment s;
  s.start_L = Vec3(0.01, -0.02, 0.005);
  s.axis_L = Vec3(0.2, -0.3, -0.9).normalized();
  s.length_m = 0.137;
  s.diameter_m = 0.023;
  s.drag_coefficient = 1.13;
  s.strips = 5;
  return s;
}

RigidState towed(const Vec3& v_W) {
  RigidState st;
  st.p_WLo = Vec3(0.4, -1.2, 0.3);
  st.R_WL = Eigen::AngleAxisd(0.7, Vec3(0.3, 0.5, -0.2).normalized()).toRotationMatrix();
  st.v_W = v_W;
  return st;
}

}  // namespace

TEST(LimbDrag, TowedCylinderAcrossTheFlowHasTheClosedFormDrag) {
  const LimbSegment s = segment();
  RigidState st = towed(Vec3::Zero());
  const Vec3 e_W = st.R_WL * s.axis_L;
  const Vec3 across = e_W.cross(Vec3(0.1, 0.7, 0.2)).normalized();
  const double u = 0.43;
  st.v_W = u * across;
  const Wrench w = limbDrag(s, st, Vec3::Zero(), kRho);
  const double expected = 0.5 * kRho * s.drag_coefficient * s.diameter_m * s.length_m * u * u;
  EXPECT_NEAR(w.force_N.norm(), expected, 1e-12 * expected);
  EXPECT_NEAR(w.force_N.normalized().dot(-across), 1.0, 1e-12);
  // Uniform load: its moment is that of the resultant at the segment's middle.
  const Vec3 mid = st.R_WL * (s.start_L + 0.5 * s.length_m * s.axis_L);
  EXPECT_LT((w.moment_Nm - mid.cross(w.force_N)).norm(), 1e-12 * expected);
}

TEST(LimbDrag, ObliqueTowOnlyTheNormalComponentCounts) {
  const LimbSegment s = segment();
  RigidState st = towed(Vec3::Zero());
  const Vec3 e_W = st.R_WL * s.axis_L;
  const Vec3 n = e_W.cross(Vec3(0.4, -0.1, 0.6)).normalized();
  const double u = 0.61, theta = 0.52;  // angle between the tow and the axis
  st.v_W = u * (std::cos(theta) * e_W + std::sin(theta) * n);
  const Wrench w = limbDrag(s, st, Vec3::Zero(), kRho);
  const double expected = 0.5 * kRho * s.drag_coefficient * s.diameter_m * s.length_m * std::pow(u * std::sin(theta), 2);
  EXPECT_NEAR(w.force_N.norm(), expected, 1e-12 * expected);
  EXPECT_LT(std::abs(w.force_N.dot(e_W)), 1e-14);  // no axial part
  EXPECT_NEAR(w.force_N.normalized().dot(-n), 1.0, 1e-12);
  // Along the axis: nothing.
  st.v_W = u * e_W;
  EXPECT_LT(limbDrag(s, st, Vec3::Zero(), kRho).force_N.norm(), 1e-15);
}

TEST(LimbDrag, TheCurrentEntersTheRelativeVelocity) {
  const LimbSegment s = segment();
  const Vec3 v(0.2, -0.1, 0.3), c(0.05, 0.12, -0.04);
  RigidState moving = towed(v), still = towed(v - c);
  const Wrench a = limbDrag(s, moving, c, kRho), b = limbDrag(s, still, Vec3::Zero(), kRho);
  EXPECT_LT((a.force_N - b.force_N).norm(), 1e-15);
  EXPECT_LT((a.moment_Nm - b.moment_Nm).norm(), 1e-15);
}

TEST(LimbDrag, TurningSegmentStripsConvergeToTheIntegral) {
  // A segment turning at W about its start, perpendicular to it: v_n(s) = W s, so the drag is
  // 1/2 rho C_D d W^2 L^3 / 3; n midpoint strips give (1 - 1/(4 n^2)) of it.
  LimbSegment s = segment();
  s.start_L = Vec3::Zero();
  RigidState st = towed(Vec3::Zero());
  const Vec3 e_W = st.R_WL * s.axis_L;
  const double W = 2.3;
  st.omega_W = W * e_W.cross(Vec3(0.3, 0.2, 0.1)).normalized();
  const double exact = 0.5 * kRho * s.drag_coefficient * s.diameter_m * W * W * std::pow(s.length_m, 3) / 3.0;
  for (int n : {1, 4, 16}) {
    s.strips = n;
    const double got = limbDrag(s, st, Vec3::Zero(), kRho).force_N.norm();
    EXPECT_NEAR(got, exact * (1.0 - 1.0 / (4.0 * n * n)), 1e-12 * exact) << n;
  }
}
