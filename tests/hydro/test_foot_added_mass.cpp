// Tests plugin/include/castor/hydro/foot_added_mass.hpp: the web's added mass normal to itself.
#include "castor/hydro/foot_added_mass.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor;
using namespace castor::hydro;

TEST(FootAddedMass, IsTheDiskOfEqualArea) {
  const double rho = 998.2, a = 0.0371;
  EXPECT_NEAR(plateAddedMass_kg(rho, M_PI * a * a), 8.0 / 3.0 * rho * a * a * a, 1e-15);
  // Scales with the area to the power 3/2 as the web opens and closes.
  const double A = 0.0048;
  EXPECT_NEAR(plateAddedMass_kg(rho, A / 3.0), plateAddedMass_kg(rho, A) / std::pow(3.0, 1.5), 1e-15);
  // The shipped extended web, 80 x 60 mm: 0.159 kg in fresh water.
  EXPECT_NEAR(plateAddedMass_kg(1000.0, 0.0048), 0.1588, 5e-4);
}

TEST(FootAddedMass, PlateOscillatingNormalToItselfFeelsMaOmegaSquaredXInPhaseWithMinusAcceleration) {
  const double rho = 1000.0, A = 0.0041, X = 0.023, omega = 2.0 * M_PI * 1.3;
  const double m_a = plateAddedMass_kg(rho, A);
  const Vec3 n = Vec3(0.3, -0.8, 0.52).normalized();
  double max_force = 0.0;
  for (int k = 0; k < 64; ++k) {
    const double t = k / 64.0 / 1.3;
    const Vec3 a = -omega * omega * X * std::sin(omega * t) * n;  // x = X sin(w t) along n
    const Vec3 F = plateAddedMassForce(m_a, n, a);
    EXPECT_LT((F + m_a * a).norm(), 1e-14);  // in phase with -a
    max_force = std::max(max_force, F.norm());
  }
  EXPECT_NEAR(max_force, m_a * omega * omega * X, 1e-12);  // amplitude m_a w^2 X
}

TEST(FootAddedMass, NoForceForMotionInThePlateItsPlane) {
  const Vec3 n = Vec3(0.3, -0.8, 0.52).normalized();
  const Vec3 in_plane = n.cross(Vec3(1.0, 0.2, -0.4));
  EXPECT_LT(plateAddedMassForce(0.16, n, in_plane * 7.3).norm(), 1e-15);
}

TEST(FootAddedMass, RotationalInertiaAboutAPointIsTheMomentOfTheNormalForce) {
  // A body rotating about O at alpha (from rest) moves the web centre at alpha x r; the moment
  // of the plate's force about O must be -I alpha with I = m_a (r x n)(r x n)^T.
  const double m_a = 0.137;
  const Vec3 r(0.11, -0.064, -0.093), n = Vec3(0.3, -0.8, 0.52).normalized();
  const Mat3 I = plateAddedInertiaAbout(m_a, r, n);
  for (const Vec3& alpha : {Vec3(1.7, -0.4, 2.2), Vec3(-0.3, 3.1, 0.8), Vec3(0.0, 0.0, -5.0)}) {
    const Vec3 M = r.cross(plateAddedMassForce(m_a, n, alpha.cross(r)));
    EXPECT_LT((M + I * alpha).norm(), 1e-14 * (1.0 + M.norm()));
  }
  EXPECT_LT((I - I.transpose()).norm(), 1e-17);
  EXPECT_NEAR(I.trace(), m_a * r.cross(n).squaredNorm(), 1e-16);  // rank one: trace = its eigenvalue
  // No inertia about axes normal to r x n: rotations about them do not move the centre along n.
  EXPECT_LT((I * r.cross(n).cross(Vec3(0.2, 0.9, -0.1))).norm(), 1e-12 * I.norm());
}
