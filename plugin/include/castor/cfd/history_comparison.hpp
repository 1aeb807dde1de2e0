#pragma once
// A force history of castor's law against the CFD's on the same motion, one component at a time,
// over the same instants (whole cycles, equally spaced):
//   normalized RMS error  sqrt(mean((law - cfd)^2)) / (max cfd - min cfd)   (the CFD's range)
//   cycle-mean error      (mean law - mean cfd) / |mean cfd|                 (the thrust's measure)
//   peak error            (max |law| - max |cfd|) / max |cfd|

#include <string>
#include <vector>

namespace castor::cfd {

struct ComponentComparison {
  double mean_cfd = 0.0, mean_law = 0.0;
  double peak_cfd = 0.0, peak_law = 0.0;  // max |value|
  double nrmse = 0.0;
  double mean_error = 0.0;  // relative to |mean cfd|; NaN when the CFD's mean is zero
  double peak_error = 0.0;  // relative to the CFD's peak
};

/// std::invalid_argument if the two differ in length, are empty, or the CFD's history is constant.
ComponentComparison compareComponent(const std::vector<double>& cfd, const std::vector<double>& law);

}  // namespace castor::cfd
