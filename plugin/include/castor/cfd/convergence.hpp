#pragma once
// The converged value of a steady run and how well it has converged: the mean force and moment
// over the last `window` (a fraction) of the iterations, and the force's change over that window,
// |F_end - F_start| / |F_end| (vectors, Euclidean norms), which the study compares with its
// tolerance (0.1 %). The spread (largest deviation of |F| from the window's mean |F|, relative) says
// whether what remains is a drift or a wobble.

#include <vector>

#include "castor/cfd/force_history.hpp"

namespace castor::cfd {

struct SteadyValue {
  Vec3 force_N = Vec3::Zero(), moment_Nm = Vec3::Zero();                 // window means
  Vec3 pressure_force_N = Vec3::Zero(), viscous_force_N = Vec3::Zero();  // window means
  double change = 0.0;                                                   // relative
  double spread = 0.0;                                                   // relative
  std::size_t window_samples = 0;
  double window_start = 0.0;  // the first iteration (time) in the window
  bool converged = false;     // change <= tolerance
};

/// std::invalid_argument for an empty history or a window outside (0, 1].
SteadyValue steadyValue(const std::vector<ForceSample>& history, double window, double tolerance);

/// Where a history shows that the solution ran away: the index of the first sample whose force or
/// moment is not finite or whose |F| exceeds runaway_N; history.size() if none does.
std::size_t firstRunaway(const std::vector<ForceSample>& history, double runaway_N);

}  // namespace castor::cfd
