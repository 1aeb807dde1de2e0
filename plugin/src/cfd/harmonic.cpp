#include "castor/cfd/harmonic.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace castor::cfd {

HarmonicFit fitHarmonic(const std::vector<double>& t, const std::vector<double>& f, double w, double t0, double t1) {
  if (t.size() != f.size()) throw std::invalid_argument("times and values differ in number");
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1) continue;
    const Eigen::Vector3d row(1.0, std::sin(w * t[i]), std::cos(w * t[i]));
    AtA += row * row.transpose();
    Atb += row * f[i];
    ++n;
  }
  if (n < 4) throw std::invalid_argument("fewer than 4 samples in the window of the harmonic fit");
  const Eigen::Vector3d x = AtA.ldlt().solve(Atb);
  HarmonicFit h;
  h.mean = x[0];
  h.sine = x[1];
  h.cosine = x[2];
  h.samples = n;
  double ss = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1) continue;
    const double r = f[i] - (x[0] + x[1] * std::sin(w * t[i]) + x[2] * std::cos(w * t[i]));
    ss += r * r;
  }
  h.rms_residual = std::sqrt(ss / static_cast<double>(n));
  return h;
}

AddedMassDamping addedMassDamping(const HarmonicFit& fit, double amplitude, double w) {
  AddedMassDamping r;
  r.added = fit.sine / (amplitude * w * w);
  r.damping = -fit.cosine / (amplitude * w);
  return r;
}

LinearQuadraticDamping splitDamping(const std::vector<double>& aw, const std::vector<double>& b) {
  if (aw.size() != b.size() || aw.empty()) throw std::invalid_argument("splitting the damping needs one run or more");
  const double k = 8.0 / (3.0 * M_PI);
  auto fit = [&](bool lin, bool quad) {
    // Least squares over the free terms; the others are 0.
    double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double x = k * aw[i];
      s11 += 1.0;
      s12 += x;
      s22 += x * x;
      r1 += b[i];
      r2 += x * b[i];
    }
    LinearQuadraticDamping d;
    if (lin && quad) {
      const double det = s11 * s22 - s12 * s12;
      d.linear = (s22 * r1 - s12 * r2) / det;
      d.quadratic = (s11 * r2 - s12 * r1) / det;
    } else if (lin) {
      d.linear = r1 / s11;
    } else {
      d.quadratic = r2 / s22;
    }
    double ss = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double e = b[i] - (d.linear + d.quadratic * k * aw[i]);
      ss += e * e;
    }
    d.rms_residual = std::sqrt(ss / static_cast<double>(b.size()));
    return d;
  };
  double lo = aw.front(), hi = aw.front();
  for (double x : aw) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!(hi - lo > 1e-9 * std::max(1.0, hi))) return fit(true, false);  // one amplitude: no way to tell the two apart
  LinearQuadraticDamping d = fit(true, true);
  if (d.linear < 0.0) d = fit(false, true);
  if (d.quadratic < 0.0) d = fit(true, false);
  return d;
}

}  // namespace castor::cfd
