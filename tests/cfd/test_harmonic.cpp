// Tests plugin/src/cfd/harmonic.cpp: added mass and damping from a forced oscillation, and the
// linear and quadratic damping from several amplitudes, against signals made with known values.
#include "castor/cfd/harmonic.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor::cfd;

TEST(Harmonic, RecoversAddedMassAndDampingOfALinearForce) {
  // q = A sin(wt): F = -a q'' - b q' + F0, with general values.
  const double A = 0.0123, w = 2 * M_PI * 0.83, a = 1.587, b = 0.291, F0 = -0.037;
  std::vector<double> t, f;
  for (int i = 0; i <= 4000; ++i) {
    const double ti = i * 1e-3;
    t.push_back(ti);
    f.push_back(F0 + a * A * w * w * std::sin(w * ti) - b * A * w * std::cos(w * ti) + 0.01 * std::sin(3 * w * ti));
  }
  const double T = 2 * M_PI / w;
  const HarmonicFit fit = fitHarmonic(t, f, w, T, 3 * T);  // two whole cycles: the third harmonic drops out
  const AddedMassDamping r = addedMassDamping(fit, A, w);
  EXPECT_NEAR(r.added, a, 1e-3 * a);
  EXPECT_NEAR(r.damping, b, 2e-3 * b);
  EXPECT_NEAR(fit.mean, F0, 1e-4);
  EXPECT_NEAR(fit.rms_residual, 0.01 / std::sqrt(2.0), 1e-3);
}

TEST(Harmonic, QuadraticDampingHasLorentzsFirstHarmonic) {
  // F = -b2 |q'| q': its equivalent linear damping is (8 / 3 pi) b2 A w.
  const double A = 0.2, w = 2 * M_PI, b2 = 0.0071;
  std::vector<double> t, f;
  for (int i = 0; i <= 20000; ++i) {
    const double ti = i * 1e-4, v = A * w * std::cos(w * ti);
    t.push_back(ti);
    f.push_back(-b2 * std::abs(v) * v);
  }
  const AddedMassDamping r = addedMassDamping(fitHarmonic(t, f, w, 0.0, 2.0), A, w);
  EXPECT_NEAR(r.damping, 8.0 / (3.0 * M_PI) * b2 * A * w, 1e-4 * b2 * A * w);
  EXPECT_NEAR(r.added, 0.0, 1e-6);
}

TEST(Harmonic, SplitsLinearAndQuadraticDamping) {
  const double b1 = 0.113, b2 = 0.0064, k = 8.0 / (3.0 * M_PI);
  std::vector<double> aw, beq;
  for (double x : {0.55, 1.1, 2.2}) aw.push_back(x), beq.push_back(b1 + k * b2 * x);
  const LinearQuadraticDamping d = splitDamping(aw, beq);
  EXPECT_NEAR(d.linear, b1, 1e-12);
  EXPECT_NEAR(d.quadratic, b2, 1e-12);
  // Damping that falls with amplitude has no non-negative quadratic term: linear alone.
  const LinearQuadraticDamping e = splitDamping({0.5, 1.0}, {0.2, 0.1});
  EXPECT_EQ(e.quadratic, 0.0);
  EXPECT_NEAR(e.linear, 0.15, 1e-12);
  // One amplitude cannot tell them apart.
  const LinearQuadraticDamping one = splitDamping({0.7, 0.7}, {0.3, 0.31});
  EXPECT_EQ(one.quadratic, 0.0);
  EXPECT_NEAR(one.linear, 0.305, 1e-12);
  EXPECT_NEAR(splitDamping({1.0}, {0.1}).linear, 0.1, 1e-15);
  EXPECT_THROW(splitDamping({}, {}), std::invalid_argument);
}
