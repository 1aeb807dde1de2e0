// Tests plugin/include/castor/hydro/munk_moment.hpp: the hull's added-mass Coriolis wrench left
// out by the implicit added mass.
#include "castor/hydro/munk_moment.hpp"

#include <gtest/gtest.h>

using namespace castor;
using namespace castor::hydro;

namespace {

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

const Vec3 kMt(0.89, 1.59, 3.77);  // the shipped hull's translational added mass, kg
const Vec3 kIa(0.0017, 0.0067, 0.0011);

}  // namespace

TEST(MunkMoment, IsFossensCoriolisTermLessWhatTheImplicitAddedMassCarries) {
  // Fossen 2011 sec. 6.3.1 for a diagonal M_A: C_A(nu) = [0, -S(M_t v); -S(M_t v), -S(I_A w)].
  // The implicit treatment carries -M_t (w x v) (in -M_t R^T a) and -w x (I_A w).
  const Vec3 v(0.31, -0.07, 0.12), w(0.23, -0.41, 0.17);
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
  C.topRightCorner<3, 3>() = -skew(kMt.cwiseProduct(v));
  C.bottomLeftCorner<3, 3>() = -skew(kMt.cwiseProduct(v));
  C.bottomRightCorner<3, 3>() = -skew(kIa.cwiseProduct(w));
  Vec6 nu;
  nu << v, w;
  const Vec6 fossen = -C * nu;
  Vec6 implicit;
  implicit << -kMt.cwiseProduct(w.cross(v)), -w.cross(kIa.cwiseProduct(w));
  const Wrench munk = munkWrench_B(kMt, v, w);
  Vec6 got;
  got << munk.force_N, munk.moment_Nm;
  EXPECT_LT((got - (fossen - implicit)).norm(), 1e-15);
}

TEST(MunkMoment, ComponentsInCastorsFrames) {
  const double u = 0.27, v = -0.09, w = 0.14;
  const Wrench m = munkWrench_B(kMt, Vec3(u, v, w), Vec3::Zero());
  EXPECT_NEAR(m.moment_Nm.x(), (kMt.y() - kMt.z()) * v * w, 1e-15);  // roll
  EXPECT_NEAR(m.moment_Nm.y(), (kMt.z() - kMt.x()) * u * w, 1e-15);  // pitch, physics.md's (A33 - A11) u w
  EXPECT_NEAR(m.moment_Nm.z(), (kMt.x() - kMt.y()) * u * v, 1e-15);  // yaw
  EXPECT_EQ(m.force_N, Vec3::Zero());                                // the force needs rotation
}

TEST(MunkMoment, ZeroForIsotropicAddedMass) {
  const Wrench m = munkWrench_B(Vec3::Constant(1.7), Vec3(0.3, -0.2, 0.45), Vec3(0.6, 0.1, -0.35));
  EXPECT_LT(m.force_N.norm(), 1e-15);
  EXPECT_LT(m.moment_Nm.norm(), 1e-15);
}

TEST(MunkMoment, NoMomentForFlowAlongABodyAxis) {
  for (int i = 0; i < 3; ++i) {
    const Vec3 v = -0.37 * Vec3::Unit(i);
    EXPECT_LT(munkWrench_B(kMt, v, Vec3::Zero()).moment_Nm.norm(), 1e-15) << i;
  }
}

TEST(MunkMoment, TurnsTheHullBroadsideToTheFlow) {
  // A rotation along the moment makes the flow seen from the body (v' = -w x v for a steady flow)
  // swing toward the axis of largest added mass: v^T M_t v grows at 2 |M|^2 > 0. For the hull
  // (A33 > A11) swimming forward and climbing (u, w > 0) the pitch moment is positive, nose down,
  // which raises the angle of attack atan(w/u).
  const Vec3 v(0.3, 0.05, 0.11);
  const Vec3 M = munkWrench_B(kMt, v, Vec3::Zero()).moment_Nm;
  EXPECT_GT(M.y(), 0.0);
  const double h = 1e-3;
  const Vec3 v_next = v - h * M.cross(v);  // the body turned by h M
  EXPECT_GT(std::atan2(v_next.z(), v_next.x()), std::atan2(v.z(), v.x()));
  const double growth = (v_next.dot(kMt.cwiseProduct(v_next)) - v.dot(kMt.cwiseProduct(v))) / h;
  EXPECT_NEAR(growth, 2.0 * M.squaredNorm(), 1e-3 * 2.0 * M.squaredNorm());
}
