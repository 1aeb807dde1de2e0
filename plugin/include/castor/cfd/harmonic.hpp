#pragma once
// Added mass and damping from a forced oscillation. A body moved as q = A sin(w t) in one degree
// of freedom feels, along it, F(t) = -a q'' - b q' + (higher harmonics) (Newman 1977, Marine
// Hydrodynamics, sec. 4.13 and 6.17): the part in phase with the acceleration gives the added
// mass (inertia) a, the part in phase with the velocity the damping b. Fitting
// F = F0 + s sin(w t) + c cos(w t) by least squares over whole cycles,
//   a = s / (A w^2),   b = -c / (A w).
// Quadratic damping F = -b2 |q'| q' has the same first harmonic as linear damping of
// b_eq = (8 / 3 pi) b2 A w (Lorentz's equivalent linearization); from runs at several amplitudes,
// b_eq(A) = b1 + (8 / 3 pi) b2 A w gives the linear and quadratic terms.

#include <vector>

namespace castor::cfd {

struct HarmonicFit {
  double mean = 0.0, sine = 0.0, cosine = 0.0;  // F = mean + sine sin(wt) + cosine cos(wt)
  double rms_residual = 0.0;                    // of the fit, same unit as F
  std::size_t samples = 0;
};

/// Least squares over the samples with t0 <= t <= t1. std::invalid_argument if fewer than 4.
HarmonicFit fitHarmonic(const std::vector<double>& t, const std::vector<double>& f, double omega_radps, double t0, double t1);

struct AddedMassDamping {
  double added = 0.0;    // kg or kg m^2
  double damping = 0.0;  // N s/m or N m s/rad (equivalent linear)
};

/// From the fit of a run with q = amplitude sin(w t).
AddedMassDamping addedMassDamping(const HarmonicFit& fit, double amplitude, double omega_radps);

struct LinearQuadraticDamping {
  double linear = 0.0, quadratic = 0.0;  // b1 (N s/m, N m s/rad) and b2 (N s^2/m^2, N m s^2/rad^2)
  double rms_residual = 0.0;             // of b_eq, same unit as b1
};

/// Least squares b_eq = b1 + (8 / 3 pi) b2 A w over runs (A_i w_i, b_eq_i); both kept >= 0 (a
/// negative one is set to 0 and the other refitted). Runs at one A w alone cannot tell the two
/// apart: b1 is then their mean and b2 = 0. std::invalid_argument without runs.
LinearQuadraticDamping splitDamping(const std::vector<double>& amplitude_times_omega, const std::vector<double>& b_eq);

}  // namespace castor::cfd
