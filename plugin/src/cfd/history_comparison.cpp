#include "castor/cfd/history_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace castor::cfd {

ComponentComparison compareComponent(const std::vector<double>& cfd, const std::vector<double>& law) {
  if (cfd.empty() || cfd.size() != law.size())
    throw std::invalid_argument("compareComponent: the histories must have the same, non-zero, number of samples");
  const auto [lo, hi] = std::minmax_element(cfd.begin(), cfd.end());
  const double range = *hi - *lo;
  if (!(range > 0.0)) throw std::invalid_argument("compareComponent: the CFD history is constant");
  ComponentComparison c;
  double sq = 0.0;
  const double n = static_cast<double>(cfd.size());
  for (std::size_t i = 0; i < cfd.size(); ++i) {
    c.mean_cfd += cfd[i] / n;
    c.mean_law += law[i] / n;
    c.peak_cfd = std::max(c.peak_cfd, std::abs(cfd[i]));
    c.peak_law = std::max(c.peak_law, std::abs(law[i]));
    sq += (law[i] - cfd[i]) * (law[i] - cfd[i]) / n;
  }
  c.nrmse = std::sqrt(sq) / range;
  c.mean_error = c.mean_cfd != 0.0 ? (c.mean_law - c.mean_cfd) / std::abs(c.mean_cfd) : std::numeric_limits<double>::quiet_NaN();
  c.peak_error = (c.peak_law - c.peak_cfd) / c.peak_cfd;
  return c;
}

}  // namespace castor::cfd
