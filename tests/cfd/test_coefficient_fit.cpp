// Tests plugin/src/cfd/coefficient_fit.cpp: the speed polynomials and the odd slopes recover the
// coefficients of exact data, and weigh relative errors as documented.
#include "castor/cfd/coefficient_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor::cfd;

TEST(CoefficientFit, RecoversASpeedPolynomial) {
  const std::vector<double> u = {0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0};
  std::vector<double> f, g;
  for (double s : u) f.push_back(0.043 * s + 1.37 * s * s), g.push_back(0.011 + 0.043 * s + 1.37 * s * s);
  for (bool relative : {true, false}) {
    const PolynomialFit p = fitSpeedPolynomial(u, f, true, relative);
    EXPECT_EQ(p.c[0], 0.0);
    EXPECT_NEAR(p.c[1], 0.043, 1e-12);
    EXPECT_NEAR(p.c[2], 1.37, 1e-12);
    EXPECT_LT(p.max_relative_residual, 1e-12);
    const PolynomialFit q = fitSpeedPolynomial(u, g, false, relative);
    EXPECT_NEAR(q.c[0], 0.011, 1e-12);
  }
  // Relative weights: a 1 % error at every point leaves every point 1 % off, not the slow ones 10 %.
  std::vector<double> noisy;
  for (std::size_t i = 0; i < u.size(); ++i) noisy.push_back(f[i] * (i % 2 ? 1.01 : 0.99));
  EXPECT_LT(fitSpeedPolynomial(u, noisy, true, true).max_relative_residual, 0.025);
  EXPECT_THROW(fitSpeedPolynomial({0.1}, {1.0}, true, true), std::invalid_argument);
  EXPECT_THROW(fitSpeedPolynomial({0.1, 0.2}, {0.0, 1.0}, true, true), std::invalid_argument);
}

TEST(CoefficientFit, OddSlopeAtZero) {
  const double k1 = -2.31, k3 = 0.47;
  std::vector<double> a = {0.13, 0.26}, f;
  for (double x : a) f.push_back(k1 * x + k3 * x * x * x);
  const OddSlope s = fitOddSlope(a, f);
  EXPECT_NEAR(s.k1, k1, 1e-12);
  EXPECT_NEAR(s.k3, k3, 1e-10);
  // Negative angles are the mirror: the same slope.
  const OddSlope m = fitOddSlope({-0.13, 0.26}, {-f[0], f[1]});
  EXPECT_NEAR(m.k1, k1, 1e-12);
  EXPECT_NEAR(fitOddSlope({0.1}, {0.5}).k1, 5.0, 1e-14);
}
