#include "castor/cfd/convergence.hpp"

#include <cmath>
#include <stdexcept>

namespace castor::cfd {

SteadyValue steadyValue(const std::vector<ForceSample>& h, double window, double tolerance) {
  if (h.empty()) throw std::invalid_argument("an empty force history has no converged value");
  if (!(window > 0.0 && window <= 1.0)) throw std::invalid_argument("the convergence window must be in (0, 1]");
  const std::size_t n = h.size();
  const std::size_t count = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(window * static_cast<double>(n))));
  const std::size_t first = n - count;
  SteadyValue v;
  v.window_samples = count;
  v.window_start = h[first].time;
  for (std::size_t i = first; i < n; ++i) {
    v.force_N += h[i].force_N;
    v.moment_Nm += h[i].moment_Nm;
    v.pressure_force_N += h[i].pressure_force_N;
    v.viscous_force_N += h[i].viscous_force_N;
  }
  const double c = static_cast<double>(count);
  v.force_N /= c;
  v.moment_Nm /= c;
  v.pressure_force_N /= c;
  v.viscous_force_N /= c;
  const double end = h.back().force_N.norm();
  v.change = end > 0.0 ? (h.back().force_N - h[first].force_N).norm() / end : 0.0;
  const double mean = v.force_N.norm();
  for (std::size_t i = first; i < n; ++i)
    if (mean > 0.0) v.spread = std::max(v.spread, std::abs(h[i].force_N.norm() - mean) / mean);
  v.converged = std::isfinite(v.change) && v.change <= tolerance;
  return v;
}

std::size_t firstRunaway(const std::vector<ForceSample>& h, double runaway_N) {
  for (std::size_t i = 0; i < h.size(); ++i)
    if (!h[i].force_N.allFinite() || !h[i].moment_Nm.allFinite() || !(h[i].force_N.norm() <= runaway_N)) return i;
  return h.size();
}

}  // namespace castor::cfd
