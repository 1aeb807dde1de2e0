#include "castor/theory/body_frame_dynamics.hpp"

#include <algorithm>
#include <cmath>

#include "castor/hydro/foot_added_mass.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/limb_drag.hpp"
#include "castor/hydro/web_added_mass.hpp"

namespace castor::theory {

BodyFrameDynamics::BodyFrameDynamics(const PostureDynamics& dyn) : dyn_(dyn) {
  const robot::RobotModel& m = dyn.model();
  const ExternalLoads& loads = dyn.loads();
  fixed_base_ = dyn.fixedBase();
  feedback_ = dyn.spec().body_motion_feedback;
  small_angle_ = dyn.spec().kinematics == scene::TheorySpec::Kinematics::small_angle;
  gravity_W_ = loads.gravity_W();
  hydrostatics_ = !gravity_W_.isZero(0.0);
  const hydro::Current& current = loads.current();
  steady_current_ = current.isSteady();
  still_water_ = steady_current_ && current.mean_W.isZero(0.0);
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    net_weight_mass_kg_ += m.links[i].inertial.mass_kg;
    if (i > 0) legs_mass_kg_ += m.links[i].inertial.mass_kg;
  }
  for (const ExternalLoads::Buoyancy& b : loads.buoyancy()) net_weight_mass_kg_ -= b.displaced_mass_kg;
  const robot::Inertial& body = m.links[0].inertial;
  c_B_ = body.com_L;
  const Mat6& M_A = dyn.addedMass_B();
  K_t_kg_ = Vec3::Constant(body.mass_kg) + M_A.diagonal().head<3>();
  I_rot_B_ = body.inertia_com_L + M_A.bottomRightCorner<3, 3>();
  for (const ExternalLoads::Foot& f : loads.feet())
    num_elements_ += static_cast<std::size_t>(std::max(1, f.geometry_L.blade_elements));
  num_limbs_ = loads.limbs().size();
  num_foot_masses_ = loads.footMasses().size();
  whole_web_law_ = loads.footAddedMassWholeLaw();
}

Rates BodyFrameDynamics::evaluate(const LegInstant& terms, double t_s, const BodyState& x) const {
  const LegTerms& legs = *terms.legs;
  const FootElementTerms* elements = terms.elements;
  Rates rates;
  if (fixed_base_) return rates;  // the body is held: nu' = 0, eta' = 0
  const ExternalLoads& loads = dyn_.loads();

  // R_WB = Rz(yaw) Ry(pitch) Rx(roll) (castor/core/euler.hpp), one sine and cosine per angle.
  const double sr = std::sin(x.rpy_rad.x()), cr = std::cos(x.rpy_rad.x());
  const double sp = std::sin(x.rpy_rad.y()), cp = std::cos(x.rpy_rad.y());
  const double sy = std::sin(x.rpy_rad.z()), cy = std::cos(x.rpy_rad.z());
  Mat3 R_WB;
  R_WB << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,      //
      -sp, cp * sr, cp * cr;
  const Vec3& v = x.v_B;
  const Vec3& w = x.omega_B;
  const Vec3 v_com_B = v + w.cross(c_B_);

  // External wrench about O: weight and buoyancy of every link.
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  if (hydrostatics_) {
    const Vec3 g_B = R_WB.transpose() * gravity_W_;
    F = net_weight_mass_kg_ * g_B;
    M = legs.weight_arm_B.cross(g_B);
  }
  const Vec3 v_c_B = still_water_ ? Vec3::Zero() : Vec3(R_WB.transpose() * loads.current().velocity_W(t_s));

  // Feet, element by element: the per-element law hydro::LinkLoads applies in each link frame,
  // here at the elements laid out by hydro::bladeElementCentre_L and moved into B (leg_motion.cpp).
  const double rho = loads.density_kgm3();
  for (std::size_t e = 0; e < num_elements_; ++e) {
    const FootElementTerms& el = elements[e];
    const Vec3 v_pt_B = feedback_ ? Vec3(v + w.cross(el.p_B) + el.u_B) : Vec3(el.u_B + Vec3(v_com_B.x(), 0.0, 0.0));
    const hydro::PlateForce pf =
        hydro::plateForce(v_pt_B - v_c_B, el.n_B, el.area_m2, rho, loads.feet()[static_cast<std::size_t>(el.foot)].law);
    const Vec3 f = pf.drag_N + pf.lift_N;
    F += f;
    M += el.p_B.cross(f);
  }

  // Limb segments, each integrated exactly along its length (hydro::segmentCrossFlowDrag, here
  // in its parts, several segments at once and component by component, so that two segments go
  // through each vector instruction): the start moves at v + w x p + u, and the velocity changes
  // along the axis at (w + w_rel) x e. The same arithmetic in the same order as the vector forms.
  constexpr std::size_t kAtOnce = hydro::kCrossFlowSegmentsAtOnce;
  for (std::size_t first = 0; first < num_limbs_; first += kAtOnce) {
    const std::size_t n = std::min(kAtOnce, num_limbs_ - first);
    const LimbSegmentTerms* sgs = terms.limbs + first;
    hydro::CrossFlowSegments in;
    hydro::CrossFlowIntegralsSoA out;
    double v0[3][kAtOnce], dv[3][kAtOnce];  // v0 and dv_ds, component c of segment i at [c][i]
    if (feedback_) {
      // v + w x p + u, w x e + du_ds
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 &p = sgs[i].p_B, &e = sgs[i].e_B, &u = sgs[i].u_B, &du = sgs[i].du_ds_B;
        v0[0][i] = (v.x() + (w.y() * p.z() - w.z() * p.y())) + u.x();
        v0[1][i] = (v.y() + (w.z() * p.x() - w.x() * p.z())) + u.y();
        v0[2][i] = (v.z() + (w.x() * p.y() - w.y() * p.x())) + u.z();
        dv[0][i] = (w.y() * e.z() - w.z() * e.y()) + du.x();
        dv[1][i] = (w.z() * e.x() - w.x() * e.z()) + du.y();
        dv[2][i] = (w.x() * e.y() - w.y() * e.x()) + du.z();
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 &u = sgs[i].u_B, &du = sgs[i].du_ds_B;
        v0[0][i] = u.x() + v_com_B.x();
        v0[1][i] = u.y() + 0.0;
        v0[2][i] = u.z() + 0.0;
        for (int c = 0; c < 3; ++c) dv[c][i] = du[c];
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      // hydro::normalPart of v0 - v_c and of dv_ds
      const Vec3& e = sgs[i].e_B;
      const double r[3] = {v0[0][i] - v_c_B.x(), v0[1][i] - v_c_B.y(), v0[2][i] - v_c_B.z()};
      const double ea = (e.x() * r[0] + e.y() * r[1]) + e.z() * r[2];
      const double eb = (e.x() * dv[0][i] + e.y() * dv[1][i]) + e.z() * dv[2][i];
      for (int c = 0; c < 3; ++c) {
        in.a[c][i] = r[c] - ea * e[c];
        in.b[c][i] = dv[c][i] - eb * e[c];
      }
      in.L[i] = sgs[i].length_m;
    }
    hydro::crossFlowIntegralsOfSegments(static_cast<int>(n), in, out);
    for (std::size_t i = 0; i < n; ++i) {
      // hydro::segmentDragFromIntegrals, its moment carried to O, written out component by
      // component: as 3-vectors GCC stored the cross products in halves and read them back whole,
      // and each read waited for both stores (perf annotate).
      const LimbSegmentTerms& sg = sgs[i];
      const double mk = -sg.k_kgm2;
      const double fx = mk * out.i0[0][i], fy = mk * out.i0[1][i], fz = mk * out.i0[2][i];
      const double gx = mk * out.i1[0][i], gy = mk * out.i1[1][i], gz = mk * out.i1[2][i];
      const Vec3 &e = sg.e_B, &p = sg.p_B;
      F.x() += fx;
      F.y() += fy;
      F.z() += fz;
      M.x() += (e.y() * gz - e.z() * gy) + (p.y() * fz - p.z() * fy);
      M.y() += (e.z() * gx - e.x() * gz) + (p.z() * fx - p.x() * fz);
      M.z() += (e.x() * gy - e.y() * gx) + (p.x() * fy - p.y() * fx);
    }
  }
  // The current's acceleration: the webs' added mass and the hull feel it.
  const Vec3 a_c_B = steady_current_ ? Vec3::Zero() : Vec3(R_WB.transpose() * loads.current().acceleration_W(t_s));

  // The webs' added mass: -M_A a_r at A_B = 0 (the rest is in the mass matrix) and, with the
  // whole law, its velocity parts and the web's moment (hydro/web_added_mass.hpp), from the web's
  // absolute velocity and angular velocity in B axes.
  for (std::size_t i = 0; i < num_foot_masses_; ++i) {
    const FootMassTerms& fm = terms.masses[i];
    const Vec3 a_B = feedback_ ? Vec3(w.cross(w.cross(fm.p_B)) + 2.0 * w.cross(fm.u_B) + fm.a_rel_B) : fm.a_rel_B;
    Vec3 f = hydro::plateAddedMassForce(fm.mass_kg, fm.n_B, a_B - a_c_B);
    if (whole_web_law_) {
      hydro::WebMotion wm;
      wm.added_mass_kg = fm.mass_kg;
      wm.added_mass_rate_kgps = fm.mass_rate_kgps;
      wm.n = fm.n_B;
      wm.omega_radps = feedback_ ? Vec3(w + fm.omega_rel_B) : fm.omega_rel_B;
      wm.v_rel_mps = (feedback_ ? Vec3(v + w.cross(fm.p_B) + fm.u_B) : Vec3(fm.u_B + Vec3(v_com_B.x(), 0.0, 0.0))) - v_c_B;
      const hydro::WebAddedMassLoad load = hydro::webAddedMassVelocityLoad(wm);
      f += load.velocityForce_N();
      M += load.moment_Nm;
    }
    F += f;
    M += fm.p_B.cross(f);
  }

  // Body: CFD fit and hull damping, Munk wrench, tow force, the current's acceleration; at the
  // centre of mass (hydro::hullLoad_B, as the plugin and ExternalLoads::bodyLoad).
  const hydro::BodyHydroLoad hull_load = hydro::hullLoad_B(loads.hull(), v_com_B - v_c_B, w, a_c_B);
  rates.cfd_extrapolated = hull_load.extrapolated;
  Vec3 F_body = hull_load.wrench_B.force_N, M_body = hull_load.wrench_B.moment_Nm;
  // Velocity-product terms of the body and its added mass, rigid at the centre of mass.
  const Vec3 f_bias = K_t_kg_.cwiseProduct(w.cross(w.cross(c_B_)));
  F_body -= f_bias;
  M_body -= w.cross(I_rot_B_ * w);
  F += F_body;
  M += M_body + c_B_.cross(F_body);

  // Legs' inertial wrench at A_B = 0.
  if (feedback_) {
    const Vec3 wxv = w.cross(v);
    const Vec3 p = legs_mass_kg_ * v + w.cross(legs.mc_B) + legs.h_rel_B.head<3>();
    const Vec3 L = legs.mc_B.cross(v) + legs.J_B * w + legs.h_rel_B.tail<3>();
    F -= w.cross(legs.mc_dot_B) + legs.h_rel_dot_B.head<3>() + w.cross(p) - legs_mass_kg_ * wxv;
    M -= legs.mc_dot_B.cross(v) + legs.J_dot_B * w + legs.h_rel_dot_B.tail<3>() + w.cross(L) + v.cross(p) - legs.mc_B.cross(wxv);
  } else {
    F -= legs.h_rel_dot_B.head<3>();
    M -= legs.h_rel_dot_B.tail<3>();
  }

  Vec6 W_B;
  W_B << F, M;
  const Vec6 A_B = legs.A_from_W_B * W_B;
  rates.accel_W << R_WB * A_B.head<3>(), R_WB * A_B.tail<3>();
  rates.nu_dot_B << A_B.head<3>() - w.cross(v), A_B.tail<3>();
  if (small_angle_) {
    rates.eta_dot << v, w;  // (3-41)
  } else {
    // Fossen 2011 eq. 2.28 (castor::eulerRatesFromBodyRates) with the sines and cosines above.
    const double tp = sp / cp;
    rates.eta_dot << R_WB * v, w.x() + (sr * w.y() + cr * w.z()) * tp, cr * w.y() - sr * w.z(), (sr * w.y() + cr * w.z()) / cp;
  }
  return rates;
}

}  // namespace castor::theory
