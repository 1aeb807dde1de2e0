#pragma once
// Roache's grid convergence index (Roache 1998, Verification and Validation in Computational
// Science and Engineering; the procedure of Celik et al. 2008, J. Fluids Eng. 130, 078001) from a
// quantity f on three grids, 1 the finest: with representative cell sizes h1 < h2 < h3 and
// r21 = h2/h1, r32 = h3/h2, e21 = f2 - f1, e32 = f3 - f2, s = sign(e32/e21), the observed order p
// solves p = |ln|e32/e21| + ln((r21^p - s)/(r32^p - s))| / ln r21 (fixed-point iteration),
//   f_ext = (r21^p f1 - f2) / (r21^p - 1),   GCI_fine = 1.25 |(f1 - f2)/f1| / (r21^p - 1).
// Monotone convergence has 0 < e32/e21 < 1; oscillatory convergence (s < 0) is flagged, as is
// divergence; the index is then not a bound of the error.

#include <string>

namespace castor::cfd {

struct GridConvergence {
  double p = 0.0;             // observed order
  double extrapolated = 0.0;  // f_ext (Richardson)
  double gci_fine = 0.0;      // relative, e.g. 0.03 for 3 %
  double r21 = 0.0, r32 = 0.0;
  std::string kind;  // "monotone", "oscillatory", "divergent" or "exact" (e21 = e32 = 0)
};

/// h: representative cell sizes (e.g. (volume / cells)^(1/3)). std::invalid_argument unless
/// h1 < h2 < h3 and f1 != 0.
GridConvergence gridConvergence(double f1, double f2, double f3, double h1, double h2, double h3);

}  // namespace castor::cfd
