#pragma once
// The posture model of posture_dynamics.hpp evaluated in the body frame from the legs' time-only
// terms (leg_motion.hpp), without the Newton-Euler recursion: the same rates to round-off
// (body_frame_dynamics_test checks every option against PostureDynamics::evaluate), at a small
// fraction of the cost. Everything is in body axes B about the body frame origin O, with the body
// twist nu = [v; w] (v the velocity of O, w the angular velocity) and the unknown
// A_B = R^T [a_O; alpha], so that nu' = [A_lin - w x v; A_ang].
//
// Legs. Their momentum about O is h_L = I_L(t) nu + h_rel(t), so their equation of motion in the
// moving frame (Featherstone, Rigid Body Dynamics Algorithms, ch. 2: a force-type vector in moving
// coordinates changes as d/dt h = h'_B + nu x* h) is
//   f_on_legs = I_L A_B + b_L,   b_L = I_L' nu + h_rel' + nu x* h_L - I_L [w x v; 0]
// with nu x* [p; L] = [w x p; w x L + v x p]; the hip wrench the legs put on the body is the
// legs' external loads minus that. Without body-motion feedback the legs ride a base translating
// at the centre of mass's surge speed: their inertial wrench is h_rel' alone and the feet see
// u_c0 e_x plus their motion relative to the body.
// Body and added mass. Rigid at the centre of mass c: at A_B = 0, force K_t (w x (w x c)) and moment
// w x (I w) about c, K_t = m_0 + M_A,t and I = I_0 + I_A (posture_dynamics.hpp's implicit added mass).
// Weight and buoyancy of every link: force (sum m - sum rho V) g_B, moment weight_arm(t) x g_B.
// Feet: each blade element at p(t) moves at v + w x p + u(t) relative to B's motion (or
// u_c0 e_x + u(t) without feedback); hydro::plateForce gives its force, as hydro::footLoad would.
// Limb segments likewise: the start at v + w x p + u, the velocity's rate along the axis
// (w + w_rel) x e, hydro::segmentCrossFlowDrag's exact integral. The webs' added mass: the web
// centre's acceleration at A_B = 0 is w x (w x p) + 2 w x u + a_rel (a_rel alone without
// feedback), its force -m_a n n^T (that - a_c) enters W_ext and the rest, m_a j j^T, the mass
// matrix (LegMotion); the law's velocity parts and the web's moment (hydro/web_added_mass.hpp)
// enter W_ext at the web's absolute velocity v + w x p + u and angular velocity w + w_rel.
// Body hydrodynamics, the Munk wrench, tow force and the current's acceleration as
// ExternalLoads::bodyLoad.
// Then A_B = M_B^-1 (W_ext - b), M_B^-1 from the terms (constant for the paper's matrices).

#include "castor/theory/body_state.hpp"
#include "castor/theory/leg_motion.hpp"
#include "castor/theory/posture_dynamics.hpp"

namespace castor::theory {

class BodyFrameDynamics {
 public:
  /// Takes the model, loads and options of the straightforward evaluation; `dyn` must outlive this.
  explicit BodyFrameDynamics(const PostureDynamics& dyn);

  /// Rates at time t_s and state x, from the legs' terms at t_s (LegMotion::compute).
  Rates evaluate(const LegInstant& terms, double t_s, const BodyState& x) const;

 private:
  const PostureDynamics& dyn_;
  std::size_t num_elements_ = 0;
  std::size_t num_limbs_ = 0;
  std::size_t num_foot_masses_ = 0;
  bool whole_web_law_ = true;  // the webs' added mass with its velocity parts
  bool fixed_base_ = false;
  bool feedback_ = true;
  bool small_angle_ = false;
  bool hydrostatics_ = false;
  bool steady_current_ = true;
  bool still_water_ = true;  // no current at all
  Vec3 gravity_W_ = Vec3::Zero();
  double net_weight_mass_kg_ = 0.0;  // sum m - sum rho V: (this) g is weight plus buoyancy
  double legs_mass_kg_ = 0.0;
  Vec3 c_B_ = Vec3::Zero();      // body centre of mass
  Vec3 K_t_kg_ = Vec3::Zero();   // body mass plus translational added mass, per body axis
  Mat3 I_rot_B_ = Mat3::Zero();  // body inertia plus rotational added mass, about c
};

}  // namespace castor::theory
