#pragma once
// The hull's hydrodynamic wrench, composed from the pure force laws the same way in both
// simulators: the CFD fit (3-29, 3-30, 3-36) acting at the centre of pressure plus the hull
// damping (hull_damping.hpp), for the body's velocity relative to the water.

#include "castor/core/types.hpp"
#include "castor/hydro/body_cfd_fit.hpp"
#include "castor/hydro/hull_damping.hpp"

namespace castor::hydro {

struct BodyHydroParams {
  CfdFit cfd;
  HullDamping damping;
  Vec3 r_cop_B = Vec3::Zero();  // centre of pressure relative to the reference point, body axes, m
};

struct BodyHydroLoad {
  Wrench wrench_B;  // body frame, moment about the reference point
  Vec3 cfd_force_B = Vec3::Zero();
  bool extrapolated = false;  // the CFD fit was used past its fitted speed
};

/// nu_rel_B = [u v w p q r]: velocity of the reference point relative to the water and angular
/// velocity, body frame.
BodyHydroLoad bodyHydroLoad(const BodyHydroParams& params, const Vec6& nu_rel_B);

}  // namespace castor::hydro
