#include "castor/theory/leg_motion.hpp"

#include <Eigen/LU>
#include <algorithm>

#include "castor/gait/gait.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/limb_drag.hpp"
#include "spatial.hpp"

namespace castor::theory {

LegMotion::LegMotion(const PostureDynamics& dyn) : dyn_(dyn), ne_(dyn.model()) {
  const robot::RobotModel& m = dyn.model();
  const auto n = static_cast<Eigen::Index>(m.numJoints());
  q_.setZero(n);
  qd_.setZero(n);
  qdd_.setZero(n);
  for (const ExternalLoads::Foot& f : dyn.loads().feet())
    num_elements_ += static_cast<std::size_t>(std::max(1, f.geometry_L.blade_elements));
  num_limbs_ = dyn.loads().limbs().size();
  num_foot_masses_ = dyn.loads().footMasses().size();
  // The part of the mass matrix that does not move with the legs, body axes about O
  // (posture_dynamics.cpp builds the same in world axes).
  const robot::Inertial& body = m.links[0].inertial;
  const Vec3& c = body.com_L;
  const Mat6 added_O = spatial::transportToOrigin(dyn.addedMass_B(), c);
  legs_in_mass_matrix_ = dyn.spec().mass_matrix == scene::TheorySpec::MassMatrix::urdf;
  if (legs_in_mass_matrix_) {
    const Mat3 J_body = body.inertia_com_L + body.mass_kg * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    M_fixed_B_ = spatial::rigidInertia(body.mass_kg, body.mass_kg * c, J_body) + added_O;
  } else {
    M_fixed_B_ = spatial::transportToOrigin(dyn.paperMassMatrix_B(), c) + added_O;
  }
}

void LegMotion::compute(double t_s, LegTerms& out, FootElementTerms* elements, LimbSegmentTerms* limbs, FootMassTerms* masses) {
  const robot::RobotModel& m = dyn_.model();
  const gait::Gait& gait = dyn_.gait();
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    const gait::JointTarget d = gait.joint(static_cast<std::size_t>(j), t_s);
    q_[j] = d.q_rad;
    qd_[j] = d.qd_radps;
    qdd_[j] = d.qdd_radps2;
  }
  // Base held at O, at rest: every link's pose and motion relative to the body, in body axes
  // (the recursion's world W is the body frame B here: T_WL is T_BL, p_com_W is in B).
  ne_.kinematics(dynamics::BaseMotion{}, q_, qd_, qdd_);
  const std::vector<dynamics::LinkKinematics>& links = ne_.links();

  out = LegTerms{};
  double m_legs = 0.0;
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    const robot::Inertial& in = m.links[i].inertial;
    const dynamics::LinkKinematics& k = links[i];
    const Mat3 R = k.T_WL.linear();
    const Mat3 I_c = R * in.inertia_com_L * R.transpose();
    const double mi = in.mass_kg;
    const Vec3 &c = k.p_com_W, &v = k.v_com_W, &w = k.omega_W, &a = k.a_com_W;
    const Mat3 S_w = spatial::skew(w);
    m_legs += mi;
    out.mc_B += mi * c;
    out.J_B += I_c + mi * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    out.mc_dot_B += mi * v;
    out.J_dot_B += S_w * I_c - I_c * S_w + mi * (2.0 * c.dot(v) * Mat3::Identity() - v * c.transpose() - c * v.transpose());
    out.h_rel_B.head<3>() += mi * v;
    out.h_rel_B.tail<3>() += I_c * w + c.cross(mi * v);
    out.h_rel_dot_B.head<3>() += mi * a;
    out.h_rel_dot_B.tail<3>() += I_c * k.alpha_W + w.cross(I_c * w) + c.cross(mi * a);
  }

  const ExternalLoads& loads = dyn_.loads();
  if (!loads.gravity_W().isZero(0.0)) {
    for (std::size_t i = 0; i < m.links.size(); ++i) out.weight_arm_B += m.links[i].inertial.mass_kg * links[i].p_com_W;
    for (const ExternalLoads::Buoyancy& b : loads.buoyancy())
      out.weight_arm_B -= b.displaced_mass_kg * (links[static_cast<std::size_t>(b.link)].T_WL * b.centre_L);
  }

  Mat6 M_B = M_fixed_B_;
  if (legs_in_mass_matrix_) M_B += spatial::rigidInertia(m_legs, out.mc_B, out.J_B);
  // The webs' added mass, inertia of the body's acceleration (ExternalLoads::footAddedMassMatrix_W).
  for (std::size_t f = 0; f < num_foot_masses_; ++f) {
    const ExternalLoads::Foot& foot = loads.footMasses()[f];
    const dynamics::LinkKinematics& k = links[static_cast<std::size_t>(foot.link)];
    FootMassTerms& fm = masses[f];
    fm.p_B = k.T_WL * foot.geometry_L.centre_L;
    fm.n_B = k.T_WL.linear() * foot.geometry_L.normal_L;
    const Vec3 r = fm.p_B - k.p_com_W;
    fm.u_B = k.v_com_W + k.omega_W.cross(r);
    fm.a_rel_B = k.a_com_W + k.alpha_W.cross(r) + k.omega_W.cross(k.omega_W.cross(r));
    fm.omega_rel_B = k.omega_W;
    const ExternalLoads::WebMass wm = loads.footAddedMassAndRate(foot, t_s);
    fm.mass_kg = wm.mass_kg;
    fm.mass_rate_kgps = wm.rate_kgps;
    M_B += spatial::directedPointInertia(fm.mass_kg, fm.n_B, fm.p_B);
  }
  out.A_from_W_B = M_B.inverse();

  // Limb segments as hydro::limbDrag_L takes them: start, axis, and the start's velocity and its
  // rate along the axis (the segment is rigid).
  for (std::size_t i = 0; i < num_limbs_; ++i) {
    const ExternalLoads::Limb& l = loads.limbs()[i];
    const dynamics::LinkKinematics& k = links[static_cast<std::size_t>(l.link)];
    const hydro::LimbSegment& g = l.segment_L;
    LimbSegmentTerms& sg = limbs[i];
    sg.p_B = k.T_WL * g.start_L;
    sg.e_B = k.T_WL.linear() * g.axis_L;
    sg.u_B = k.v_com_W + k.omega_W.cross(sg.p_B - k.p_com_W);
    sg.du_ds_B = k.omega_W.cross(sg.e_B);
    sg.length_m = g.length_m;
    sg.k_kgm2 = hydro::crossFlowDragFactor(g, loads.density_kgm3());
  }

  // Blade elements as hydro::footLoad_L lays them out: N strips of equal area along the foot axis.
  std::size_t e = 0;
  for (std::size_t f = 0; f < loads.feet().size(); ++f) {
    const ExternalLoads::Foot& foot = loads.feet()[f];
    const dynamics::LinkKinematics& k = links[static_cast<std::size_t>(foot.link)];
    const hydro::FootGeometry& g = foot.geometry_L;
    const int n = std::max(1, g.blade_elements);
    const double area = foot.web.area_m2(gait, t_s);
    const Mat3 R = k.T_WL.linear();
    for (int i = 0; i < n; ++i, ++e) {
      FootElementTerms& el = elements[e];
      el.p_B = k.T_WL * hydro::bladeElementCentre_L(g, i, n);
      el.n_B = R * g.normal_L;
      el.u_B = k.v_com_W + k.omega_W.cross(el.p_B - k.p_com_W);
      el.area_m2 = area / n;
      el.foot = static_cast<int>(f);
    }
  }
}

}  // namespace castor::theory
