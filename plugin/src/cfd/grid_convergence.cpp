#include "castor/cfd/grid_convergence.hpp"

#include <cmath>
#include <stdexcept>

namespace castor::cfd {

GridConvergence gridConvergence(double f1, double f2, double f3, double h1, double h2, double h3) {
  if (!(h1 > 0.0 && h1 < h2 && h2 < h3)) throw std::invalid_argument("grid convergence needs cell sizes h1 < h2 < h3");
  if (f1 == 0.0) throw std::invalid_argument("grid convergence of a quantity that is 0 on the finest grid");
  GridConvergence g;
  g.r21 = h2 / h1;
  g.r32 = h3 / h2;
  const double e21 = f2 - f1, e32 = f3 - f2;
  if (e21 == 0.0 && e32 == 0.0) {
    g.kind = "exact";
    g.extrapolated = f1;
    return g;
  }
  if (e21 == 0.0) {  // the finest two agree exactly: the error estimate is 0 but the order undefined
    g.kind = "monotone";
    g.extrapolated = f1;
    g.p = INFINITY;
    return g;
  }
  const double ratio = e32 / e21;
  const double s = ratio >= 0.0 ? 1.0 : -1.0;
  // |e32| > |e21|: the change shrinks towards the fine grid, the grids converge.
  g.kind = ratio < 0.0 ? "oscillatory" : (std::abs(e32) > std::abs(e21) ? "monotone" : "divergent");
  double p = std::abs(std::log(std::abs(ratio))) / std::log(g.r21);
  for (int i = 0; i < 200; ++i) {
    const double q = std::log((std::pow(g.r21, p) - s) / (std::pow(g.r32, p) - s));
    const double next = std::abs(std::log(std::abs(ratio)) + q) / std::log(g.r21);
    if (!std::isfinite(next)) break;
    if (std::abs(next - p) < 1e-12 * std::max(1.0, p)) {
      p = next;
      break;
    }
    p = next;
  }
  g.p = p;
  const double rp = std::pow(g.r21, p);
  g.extrapolated = (rp * f1 - f2) / (rp - 1.0);
  g.gci_fine = 1.25 * std::abs(e21 / f1) / (rp - 1.0);
  return g;
}

}  // namespace castor::cfd
