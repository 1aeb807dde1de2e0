#pragma once
// Hydrostatics (physics.md 4.3): buoyancy rho g V acts upward at the centre of buoyancy; the
// weight m g (applied by the simulator itself) acts at the centre of mass. The paper assumes a
// neutrally buoyant body and models neither.

#include "castor/core/types.hpp"

namespace castor::hydro {

/// Buoyancy force in world coordinates: -rho V g_W (g_W is the gravity vector, e.g. [0 0 -9.81]).
inline Vec3 buoyancyForce_W(double rho_kgm3, double volume_m3, const Vec3& gravity_W) {
  return -rho_kgm3 * volume_m3 * gravity_W;
}

}  // namespace castor::hydro
