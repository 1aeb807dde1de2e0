// Tests plugin/src/cfd/convergence.cpp: the converged value and the change over the last
// iterations of a steady run's force history.
#include "castor/cfd/convergence.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor;
using namespace castor::cfd;

TEST(Convergence, MeanAndChangeOverTheWindow) {
  // F = F_inf (1 + e^{-n/150}) in x, a constant in z: the change over the last 10 % is known.
  std::vector<ForceSample> h;
  const Vec3 F_inf(-0.213, 0.0, 0.0127);
  for (int n = 1; n <= 2000; ++n) {
    ForceSample s;
    s.time = n;
    s.force_N = Vec3(F_inf.x() * (1.0 + std::exp(-n / 150.0)), 0.0, F_inf.z());
    s.moment_Nm = Vec3(0.0, 0.001 * n, 0.0);
    h.push_back(s);
  }
  const SteadyValue v = steadyValue(h, 0.1, 1e-3);
  EXPECT_EQ(v.window_samples, 200u);
  EXPECT_EQ(v.window_start, 1801.0);
  const double x1801 = F_inf.x() * (1.0 + std::exp(-1801 / 150.0)), x2000 = F_inf.x() * (1.0 + std::exp(-2000 / 150.0));
  EXPECT_NEAR(v.change, std::abs(x2000 - x1801) / Vec3(x2000, 0, F_inf.z()).norm(), 1e-15);
  EXPECT_TRUE(v.converged);  // about 4e-6
  EXPECT_NEAR(v.moment_Nm.y(), 0.001 * (1801 + 2000) / 2.0, 1e-12);
  const SteadyValue early = steadyValue(std::vector<ForceSample>(h.begin(), h.begin() + 300), 0.1, 1e-3);
  EXPECT_FALSE(early.converged);
  EXPECT_THROW(steadyValue({}, 0.1, 1e-3), std::invalid_argument);
  EXPECT_THROW(steadyValue(h, 0.0, 1e-3), std::invalid_argument);
}

TEST(Convergence, ARunawayIsTheFirstNonFiniteOrHugeSample) {
  std::vector<ForceSample> h(5);
  for (std::size_t i = 0; i < h.size(); ++i) h[i].force_N = Vec3(0.1 * (i + 1), 0.0, 0.0);
  EXPECT_EQ(firstRunaway(h, 1.0), 5u);
  h[3].force_N.y() = 2.0;
  EXPECT_EQ(firstRunaway(h, 1.0), 3u);
  h[1].moment_Nm.z() = NAN;
  EXPECT_EQ(firstRunaway(h, 1.0), 1u);
  h[0].force_N.x() = INFINITY;
  EXPECT_EQ(firstRunaway(h, 1e300), 0u);
}
