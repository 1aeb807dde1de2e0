#pragma once
// A counter-inertia that makes the webs' lagged added mass stable in Bullet (docs/physics.md §4.6).
//
// The reference applies the webs' added-mass force F = -m_a n n^T a_p explicitly, with the body's
// acceleration of the last step (Bullet's step cannot take a force that depends on the
// acceleration it is solving for). A lagged force -M a_{k-1} on a body of inertia I gives the
// recurrence I a_k = f - M a_{k-1}, which diverges once M > I: on the shipped realizable body the
// webs, about 0.15 m out on the legs, carry more rotational added inertia (m_a (r x n)^2) than the
// hull has. The standard cure in partitioned fluid-structure coupling is an artificial added mass:
// fold a constant estimate C of the lagged inertia into the body's Bullet inertia and apply
// +C alpha_{k-1} (plus its gyroscopic term) explicitly beside the webs' lagged force. Bullet then
// solves (I + C) a_k = f + (C - M(t)) a_{k-1}: the same equation as the implicit I a = f - M a up
// to (C - M) (a_k - a_{k-1}), and stable while C - M(t) is smaller than I + C, which holds for
// any 0 <= M(t) <= C + I. C is taken as the largest diagonal, in body axes about the body's
// centre of mass, of the webs' rotational added inertia over one steady gait cycle, with its two
// smaller moments raised, if need be, until C keeps the triangle inequality of a rigid body's
// principal inertias (so an engine that checks it, MuJoCo, takes C too).

#include <vector>

#include "castor/core/types.hpp"
#include "castor/gait/gait.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/water_loads.hpp"
#include "castor/robot/robot_model.hpp"

namespace castor::reference {

/// A web with added mass: its link, geometry (URDF link frame) and area schedule.
using WebSpec = hydro::WaterLoads::Foot;

/// Diagonal of the counter-inertia C (kg m^2, the body link's axes, about the body's centre of
/// mass) for these webs on this robot under this gait, sampled at `samples` instants of one cycle
/// after the start-up ramp. Zero without webs.
Vec3 webCounterInertia_L(const robot::RobotModel& model, const gait::Gait& gait, const std::vector<WebSpec>& webs,
                         double rho_kgm3, int samples = 200);

}  // namespace castor::reference
