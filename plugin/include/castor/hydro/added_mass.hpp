#pragma once
// Diagonal added mass of the body, M_A = diag(X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot)
// given as positive masses and inertias (Fossen 2011 sec. 6.3). Implemented stably
// (physics.md 4.3): the rotational part and the isotropic part of the translational added mass
// are folded into the body's rigid-body inertia, with a matching upward force m_fold g so its
// weight is unchanged; only the small anisotropic remainder is applied as an explicit force from
// the previous step's acceleration, which stays stable because the remainder is smaller than
// the augmented mass.

#include "castor/core/types.hpp"

namespace castor::hydro {

struct AddedMassSplit {
  double folded_mass_kg = 0.0;              // added to the link's mass
  Vec3 folded_inertia_kgm2 = Vec3::Zero();  // added to the link's principal inertia (body axes)
  Vec3 residual_mass_kg = Vec3::Zero();     // per body axis, applied explicitly
};

/// added_mass: [m_x m_y m_z (kg) I_x I_y I_z (kg m^2)], all >= 0.
AddedMassSplit splitAddedMass(const Vec6& added_mass);

/// Explicit residual force, body frame: -residual .* a_B, with a_B the body's translational
/// acceleration relative to inertial space (the current's share is in fluidAccelerationForce_B).
/// Total added-mass force: M_A (a_current - a) = -M_fold a (in the inertia) - residual a + M_A a_current.
Vec3 residualAddedMassForce_B(const AddedMassSplit& split, const Vec3& a_body_B);

/// Force of an accelerating uniform current on a body of displaced volume V (Froude-Krylov plus
/// added mass): (rho V I + M_A,trans) a_current, body frame. Zero for a steady current.
Vec3 fluidAccelerationForce_B(double rho_kgm3, double volume_m3, const Vec3& added_mass_trans_kg, const Vec3& a_current_B);

}  // namespace castor::hydro
