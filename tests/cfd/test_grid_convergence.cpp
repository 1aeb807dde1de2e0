// Tests plugin/src/cfd/grid_convergence.cpp: Roache's GCI against a quantity with a known error
// expansion f(h) = f0 + C h^p, on refinement ratios that are equal and that differ.
#include "castor/cfd/grid_convergence.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor::cfd;

TEST(GridConvergence, RecoversTheOrderAndTheLimit) {
  const double f0 = -0.3721, C = 0.87, p = 1.73;
  auto f = [&](double h) { return f0 + C * std::pow(h, p); };
  for (const auto& [h1, h2, h3] : {std::tuple{0.01, 0.014, 0.0196}, std::tuple{0.01, 0.013, 0.0182}}) {
    const GridConvergence g = gridConvergence(f(h1), f(h2), f(h3), h1, h2, h3);
    EXPECT_EQ(g.kind, "monotone");
    EXPECT_NEAR(g.p, p, 1e-8);
    EXPECT_NEAR(g.extrapolated, f0, 1e-10);
    // GCI = 1.25 |e21 / f1| / (r^p - 1): with the exact order, 1.25 times the true error of f1.
    EXPECT_NEAR(g.gci_fine, 1.25 * std::abs((f(h1) - f0) / f(h1)), 1e-9);
  }
}

TEST(GridConvergence, FlagsOscillationAndDivergence) {
  EXPECT_EQ(gridConvergence(1.0, 1.1, 0.95, 1.0, 1.4, 1.96).kind, "oscillatory");
  EXPECT_EQ(gridConvergence(1.0, 1.1, 1.12, 1.0, 1.4, 1.96).kind, "divergent");
  EXPECT_EQ(gridConvergence(2.0, 2.0, 2.0, 1.0, 1.4, 1.96).kind, "exact");
  EXPECT_THROW(gridConvergence(1.0, 1.1, 1.2, 1.0, 0.9, 1.96), std::invalid_argument);
  EXPECT_THROW(gridConvergence(0.0, 1.1, 1.2, 1.0, 1.4, 1.96), std::invalid_argument);
}
