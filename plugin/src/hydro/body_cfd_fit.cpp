#include "castor/hydro/body_cfd_fit.hpp"

#include <cmath>

namespace castor::hydro {

namespace {
double poly(const std::array<double, 3>& c, double s) { return c[0] + s * (c[1] + s * c[2]); }
}  // namespace

CfdForce bodyCfdForce(const CfdFit& fit, double u_rel_mps) {
  const double s = std::abs(u_rel_mps);
  CfdForce out;
  if (s == 0.0) {
    // No flow, no fluid force: the constant terms model offsets of a moving body, not a still one.
    return out;
  }
  const double sign = u_rel_mps > 0.0 ? 1.0 : -1.0;
  out.force_B = Vec3(-sign * poly(fit.x, s), poly(fit.y, s), poly(fit.z, s));
  out.extrapolated = s > fit.max_speed_mps;
  return out;
}

}  // namespace castor::hydro
