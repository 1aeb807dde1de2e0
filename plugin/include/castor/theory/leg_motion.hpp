#pragma once
// The legs' motion relative to the body, as the body-frame evaluation of the posture model needs
// it (body_frame_dynamics.hpp). The gait prescribes every joint, so in the body frame B (origin O
// at the root link's URDF frame, body axes) everything about the legs' motion relative to the body
// is a function of time alone:
//   I_L(t)   = sum_i [m_i 1, -S(m_i c_i); S(m_i c_i), I_ci - m_i S(c_i)^2]   legs' inertia about O
//   h_rel(t) = sum_i [m_i v_ci; I_ci w_i + c_i x m_i v_ci]                   their momentum relative to B
// (c_i, v_ci the link's centre of mass and its velocity relative to B, w_i its angular velocity
// relative to B, I_ci its inertia about the centre of mass in B axes), their rates of change in B
//   dI_L/dt: m_i c_i -> m_i v_ci,  I_ci -> S(w_i) I_ci - I_ci S(w_i),  -m S(c)^2 -> m (2 c.v 1 - v c^T - c v^T)
//   dh_rel/dt = sum_i [m_i a_ci; I_ci alpha_i + w_i x I_ci w_i + c_i x m_i a_ci]
// the feet's blade elements (centre, web normal, velocity relative to B, area), the limb segments'
// segments (start, axis, their velocities relative to B), the webs' added mass (centre, normal,
// velocity and acceleration relative to B, mass), the first moment
// of weight and buoyancy, and the inverse of the 6x6 matrix that multiplies the body's
// acceleration (posture_dynamics.hpp). All of them come from one Newton-Euler outward pass
// (dynamics/newton_euler.hpp) with the base held still at O: the link poses and motions it returns
// are then those relative to B.

#include <vector>

#include "castor/core/types.hpp"
#include "castor/dynamics/newton_euler.hpp"
#include "castor/theory/posture_dynamics.hpp"

namespace castor::theory {

/// One blade element of a foot at one instant, body axes, positions relative to O.
struct FootElementTerms {
  Vec3 p_B = Vec3::Zero();  // element centre, m
  Vec3 n_B = Vec3::Zero();  // web normal (unit)
  Vec3 u_B = Vec3::Zero();  // velocity of the element centre relative to the body, m/s
  double area_m2 = 0.0;     // the element's share of the web area now
  int foot = 0;             // index into ExternalLoads::feet() (its coefficient law)
};

/// One limb segment's cross-flow drag terms at one instant (hydro::segmentCrossFlowDrag's
/// arguments), body axes, positions relative to O.
struct LimbSegmentTerms {
  Vec3 p_B = Vec3::Zero();      // segment start, m
  Vec3 e_B = Vec3::Zero();      // segment axis (unit)
  Vec3 u_B = Vec3::Zero();      // velocity of the start relative to the body, m/s
  Vec3 du_ds_B = Vec3::Zero();  // its rate along the axis, w_rel x e, 1/s
  double length_m = 0.0;
  double k_kgm2 = 0.0;  // 1/2 rho C_D d
};

/// One web's added mass at one instant, body axes, positions relative to O.
struct FootMassTerms {
  Vec3 p_B = Vec3::Zero();          // web centre, m
  Vec3 n_B = Vec3::Zero();          // web normal (unit)
  Vec3 u_B = Vec3::Zero();          // velocity of the web centre relative to the body, m/s
  Vec3 a_rel_B = Vec3::Zero();      // its acceleration relative to the body, m/s^2
  Vec3 omega_rel_B = Vec3::Zero();  // the web's angular velocity relative to the body, rad/s
  double mass_kg = 0.0;             // the web's added mass now (hydro::plateAddedMass_kg)
  double mass_rate_kgps = 0.0;      // its rate (zero with the acceleration-only law)
};

struct LegTerms;

/// Everything LegMotion::compute fills for one instant.
struct LegInstant {
  const LegTerms* legs = nullptr;
  const FootElementTerms* elements = nullptr;  // numElements()
  const LimbSegmentTerms* limbs = nullptr;     // numLimbSegments()
  const FootMassTerms* masses = nullptr;       // numFootMasses()
};

/// The time-only terms of the legs (every link but the body), body axes, about O.
struct LegTerms {
  Vec3 mc_B = Vec3::Zero();      // sum m_i c_i, kg m
  Mat3 J_B = Mat3::Zero();       // rotational inertia about O, kg m^2
  Vec3 mc_dot_B = Vec3::Zero();  // d/dt in B of the two above
  Mat3 J_dot_B = Mat3::Zero();
  Vec6 h_rel_B = Vec6::Zero();  // [linear; angular about O] momentum relative to B
  Vec6 h_rel_dot_B = Vec6::Zero();
  Vec3 weight_arm_B = Vec3::Zero();  // sum m_i c_i - sum rho V_k b_k over every link, body included:
                                     // weight and buoyancy have the moment weight_arm x g_B about O
  Mat6 A_from_W_B = Mat6::Zero();    // A_B = A_from_W_B W_B: inverse of the mass matrix, body axes
                                     // (the webs' added mass included, PostureDynamics::massMatrix_W)
};

class LegMotion {
 public:
  /// The straightforward model's robot, gait, loads and mass-matrix choice; `dyn` must outlive this.
  explicit LegMotion(const PostureDynamics& dyn);

  /// Blade elements of all feet, in ExternalLoads::feet() order.
  std::size_t numElements() const { return num_elements_; }

  /// Limb segments, in ExternalLoads::limbs() order.
  std::size_t numLimbSegments() const { return num_limbs_; }
  /// Webs with added mass, ExternalLoads::footMasses().
  std::size_t numFootMasses() const { return num_foot_masses_; }

  /// The terms at time t_s; `elements`, `limbs` and `masses` have numElements(), numLimbSegments() and
  /// numFootMasses() entries (null where that number is zero).
  void compute(double t_s, LegTerms& legs, FootElementTerms* elements, LimbSegmentTerms* limbs, FootMassTerms* masses);

 private:
  const PostureDynamics& dyn_;
  dynamics::NewtonEuler ne_;
  Eigen::VectorXd q_, qd_, qdd_;
  std::size_t num_elements_ = 0;
  std::size_t num_limbs_ = 0;
  std::size_t num_foot_masses_ = 0;
  bool legs_in_mass_matrix_ = true;  // mass_matrix = "urdf": the legs' inertia at q(t) is in it
  Mat6 M_fixed_B_ = Mat6::Zero();    // the rest of the mass matrix: body and added mass, or the paper's
};

}  // namespace castor::theory
