#include "castor/cfd/coefficient_fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace castor::cfd {

PolynomialFit fitSpeedPolynomial(const std::vector<double>& u, const std::vector<double>& f, bool through_zero, bool relative) {
  const int free = through_zero ? 2 : 3;
  if (u.size() != f.size() || static_cast<int>(u.size()) < free)
    throw std::invalid_argument("a speed polynomial needs at least as many points as coefficients");
  Eigen::MatrixXd A(u.size(), free);
  Eigen::VectorXd b(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (relative && f[i] == 0.0) throw std::invalid_argument("a point of a relative fit is 0");
    const double w = relative ? 1.0 / std::abs(f[i]) : 1.0;
    const double s = std::abs(u[i]);
    int j = 0;
    if (!through_zero) A(i, j++) = w;
    A(i, j++) = w * s;
    A(i, j++) = w * s * s;
    b[i] = w * f[i];
  }
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
  PolynomialFit p;
  int j = 0;
  if (!through_zero) p.c[0] = x[j++];
  p.c[1] = x[j++];
  p.c[2] = x[j++];
  double ss = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double s = std::abs(u[i]);
    const double model = p.c[0] + p.c[1] * s + p.c[2] * s * s;
    if (f[i] != 0.0) p.max_relative_residual = std::max(p.max_relative_residual, std::abs(model - f[i]) / std::abs(f[i]));
    ss += (model - f[i]) * (model - f[i]);
  }
  p.rms_residual = std::sqrt(ss / static_cast<double>(u.size()));
  return p;
}

OddSlope fitOddSlope(const std::vector<double>& a, const std::vector<double>& f) {
  if (a.empty() || a.size() != f.size()) throw std::invalid_argument("an odd slope needs one point or more");
  OddSlope s;
  if (a.size() == 1) {
    s.k1 = f[0] / a[0];
    return s;
  }
  Eigen::MatrixXd A(a.size(), 2);
  Eigen::VectorXd b(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    A(i, 0) = a[i];
    A(i, 1) = a[i] * a[i] * a[i];
    b[i] = f[i];
  }
  const Eigen::Vector2d x = A.colPivHouseholderQr().solve(b);
  s.k1 = x[0];
  s.k3 = x[1];
  return s;
}

}  // namespace castor::cfd
