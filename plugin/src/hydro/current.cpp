#include "castor/hydro/current.hpp"

#include <cmath>

namespace castor::hydro {

Vec3 Current::velocity_W(double t_s) const {
  if (isSteady()) return mean_W;
  return mean_W + amplitude_W * std::sin(2.0 * M_PI * frequency_hz * t_s + phase_rad);
}

Vec3 Current::acceleration_W(double t_s) const {
  if (isSteady()) return Vec3::Zero();
  const double w = 2.0 * M_PI * frequency_hz;
  return amplitude_W * (w * std::cos(w * t_s + phase_rad));
}

}  // namespace castor::hydro
