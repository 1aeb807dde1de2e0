#pragma once
// The hull's hydrodynamic wrench, composed from the pure force laws the same way in both
// simulators: the CFD fit (3-29, 3-30, 3-36) acting at the centre of pressure plus the hull
// damping (hull_damping.hpp), for the body's velocity relative to the water (bodyHydroLoad); and
// with the Munk wrench, the tow force and an accelerating current's push, everything the plugin,
// ExternalLoads and the body-frame evaluation put on the hull in its own axes (hullLoad_B).

#include "castor/core/types.hpp"
#include "castor/hydro/added_mass.hpp"
#include "castor/hydro/body_cfd_fit.hpp"
#include "castor/hydro/hull_damping.hpp"
#include "castor/hydro/munk_moment.hpp"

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

/// Which hull loads a simulator applies, and their parameters: everything the water puts on the
/// hull that is a function of its velocity relative to the water and the current's acceleration,
/// at the centre of mass (buoyancy and the implicit added mass are the simulators' own).
struct HullLoadParams {
  bool cfd_and_damping = false;             // bodyHydroLoad (docs/physics.md §4.2)
  BodyHydroParams body;                     // reference point: the centre of mass
  bool munk_moment = false;                 // munkWrench_B (docs/physics.md §4.6)
  Vec3 added_mass_trans_kg = Vec3::Zero();  // diag of the translational added mass, kg
  Vec3 tow_force_B = Vec3::Zero();          // N, body axes
  bool accelerating_current = false;        // fluidAccelerationForce_B (docs/physics.md §4.4)
  double rho_kgm3 = 1000.0;
  double volume_m3 = 0.0;  // the hull's displaced volume
};

/// The hull's wrench, body axes, about the centre of mass, in one order for both simulators: CFD
/// fit and hull damping, Munk wrench, tow force, the accelerating current's force. v_rel_B: the
/// centre of mass's velocity relative to the water; omega_B: angular velocity; a_current_B: the
/// current's acceleration (read only with accelerating_current), all body axes.
/// In line, and forced to be (GCC otherwise calls it): the theory's body-frame evaluation calls
/// it at every stage.
[[gnu::always_inline]] inline BodyHydroLoad hullLoad_B(const HullLoadParams& params, const Vec3& v_rel_B, const Vec3& omega_B,
                                                       const Vec3& a_current_B) {
  BodyHydroLoad out;
  if (params.cfd_and_damping) {
    Vec6 nu_rel_B;
    nu_rel_B << v_rel_B, omega_B;
    out = bodyHydroLoad(params.body, nu_rel_B);
  }
  if (params.munk_moment) out.wrench_B += munkWrench_B(params.added_mass_trans_kg, v_rel_B, omega_B);
  out.wrench_B.force_N += params.tow_force_B;
  if (params.accelerating_current)
    out.wrench_B.force_N += fluidAccelerationForce_B(params.rho_kgm3, params.volume_m3, params.added_mass_trans_kg, a_current_B);
  return out;
}

}  // namespace castor::hydro
