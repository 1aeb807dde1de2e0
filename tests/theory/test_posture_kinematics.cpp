// Tests plugin/src/theory/posture_kinematics.cpp: eta' = J(eta) nu against the derivative of the
// rotation, and the paper's small-angle form (3-41).

#include <gtest/gtest.h>

#include "castor/core/euler.hpp"
#include "castor/theory/posture_kinematics.hpp"

namespace castor {
namespace {

using K = scene::TheorySpec::Kinematics;

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

Mat3 R(const Vec3& rpy) { return rotationFromEuler({rpy.x(), rpy.y(), rpy.z()}); }

TEST(PostureKinematics, EulerRatesReproduceTheBodyAngularVelocity) {
  const Vec3 rpy(0.31, -0.47, 2.2);
  Vec6 nu;
  nu << 0.4, -0.13, 0.22, 0.7, -0.35, 0.9;
  const Vec6 eta_dot = theory::postureRate(K::euler_rates, rpy, nu);
  // dR/dt = R S(omega_B), by central differences along the Euler-angle rates.
  const double h = 1e-6;
  const Mat3 dR = (R(rpy + h * eta_dot.tail<3>()) - R(rpy - h * eta_dot.tail<3>())) / (2 * h);
  EXPECT_LT((dR - R(rpy) * skew(nu.tail<3>())).norm(), 1e-8);
  EXPECT_LT((eta_dot.head<3>() - R(rpy) * nu.head<3>()).norm(), 1e-15);
}

TEST(PostureKinematics, SmallAngleIsThePapersDoubleIntegral) {
  Vec6 nu;
  nu << 0.4, -0.13, 0.22, 0.7, -0.35, 0.9;
  const Vec6 paper = theory::postureRate(K::small_angle, Vec3(0.31, -0.47, 2.2), nu);
  EXPECT_EQ(paper, nu);
  // At zero angles the two agree; away from them they do not.
  EXPECT_LT((theory::postureRate(K::euler_rates, Vec3::Zero(), nu) - nu).norm(), 1e-15);
  EXPECT_GT((theory::postureRate(K::euler_rates, Vec3(0.31, -0.47, 2.2), nu) - nu).norm(), 0.1);
}

}  // namespace
}  // namespace castor
