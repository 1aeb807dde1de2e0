#include "castor/theory/external_loads.hpp"

#include "castor/hydro/buoyancy.hpp"
#include "castor/hydro/foot_added_mass.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/link_loads.hpp"
#include "castor/scene/water_loads.hpp"
#include "castor/hydro/web_added_mass.hpp"
#include "spatial.hpp"

namespace castor::theory {

ExternalLoads::ExternalLoads(const scene::Scene& sc, const scene::TheorySpec& spec, const gait::Gait& gait,
                             const robot::RobotModel& model)
    : ExternalLoads(scene::waterLoads(sc), spec, gait, model) {}

ExternalLoads::ExternalLoads(const hydro::WaterLoads& water, const scene::TheorySpec& spec, const gait::Gait& gait,
                             const robot::RobotModel& model)
    : gait_(gait),
      model_(model),
      density_kgm3_(water.density_kgm3),
      current_(water.current),
      gravity_W_(spec.hydrostatics ? water.gravity_W : Vec3::Zero()) {
  for (Foot foot : water.feet) {
    if (spec.foot_force_at_centre) foot.geometry_L.blade_elements = 1;  // the paper's single point (3-20)
    feet_.push_back(foot);
  }
  if (spec.limb_drag) limbs_ = water.limbs;
  if (spec.foot_added_mass) foot_masses_ = water.webs;
  // The fluid-acceleration force acts on the hull whenever buoyancy is modelled, as in the
  // reference; the weights and buoyancies only with the theory's hydrostatics.
  if (spec.hydrostatics)
    for (const hydro::WaterLoads::Buoyancy& b : water.buoyancy)
      buoyancy_.push_back({b.link, water.density_kgm3 * b.volume_m3,
                           hydro::buoyancyForce_W(water.density_kgm3, b.volume_m3, water.gravity_W), b.centre_L});
  foot_added_mass_whole_law_ = water.web_added_mass_whole_law;
  // The feet and limbs in their URDF link frames, grouped by link (hydro/link_loads.hpp).
  std::vector<hydro::LinkLoads::Foot> feet_L;
  for (const Foot& f : feet_) feet_L.push_back({f.link, f.geometry_L, f.law});
  std::vector<hydro::LinkLoads::Limb> limbs_L;
  for (const Limb& l : limbs_) limbs_L.push_back({l.link, l.segment_L});
  limb_loads_ = hydro::LinkLoads(std::move(feet_L), std::move(limbs_L), density_kgm3_);
  wet_links_ = limb_loads_.links();
  foot_area_m2_.resize(feet_.size());
  hull_ = water.hullParams(model.links[0].inertial.com_L);
  hull_.munk_moment = hull_.munk_moment && spec.munk_moment;
}

void ExternalLoads::limbLoads(double t_s, const std::vector<dynamics::LinkKinematics>& links, std::vector<Wrench>& ext_W) const {
  velocityLoads(t_s, links, ext_W);
  addAccelerationLoads(t_s, links, ext_W);
}

void ExternalLoads::velocityLoads(double t_s, const std::vector<dynamics::LinkKinematics>& links,
                                  std::vector<Wrench>& ext_W) const {
  ext_W.assign(links.size(), Wrench{});
  const Vec3 v_c_W = current_.velocity_W(t_s);
  // Feet and limb segments, each link in its URDF frame; their moments are about the link
  // origin, moved to the centre of mass after.
  for (std::size_t k = 0; k < feet_.size(); ++k) foot_area_m2_[k] = feet_[k].web.area_m2(gait_, t_s);
  const auto link_frame = [&links](std::size_t i) {
    const dynamics::LinkKinematics& k = links[i];
    RigidState s;
    s.p_WLo = k.T_WL.translation();
    s.R_WL = k.T_WL.linear();
    s.omega_W = k.omega_W;
    s.v_W = k.v_com_W + k.omega_W.cross(s.p_WLo - k.p_com_W);
    return s;
  };
  limb_loads_.addWrenches_W(link_frame, v_c_W, foot_area_m2_, ext_W);
  for (int i : wet_links_) {
    const dynamics::LinkKinematics& k = links[static_cast<std::size_t>(i)];
    Wrench& w = ext_W[static_cast<std::size_t>(i)];
    w.moment_Nm += (k.T_WL.translation() - k.p_com_W).cross(w.force_N);
  }
  // The webs' added mass, its parts that follow the present velocities (hydro/web_added_mass.hpp).
  if (!foot_added_mass_whole_law_) return;
  for (const Foot& f : foot_masses_) {
    const dynamics::LinkKinematics& k = links[static_cast<std::size_t>(f.link)];
    const Vec3 r = k.T_WL * f.geometry_L.centre_L - k.p_com_W;  // centre of mass -> web centre
    const WebMass wm = footAddedMassAndRate(f, t_s);
    hydro::WebMotion m;
    m.added_mass_kg = wm.mass_kg;
    m.added_mass_rate_kgps = wm.rate_kgps;
    m.n = k.T_WL.linear() * f.geometry_L.normal_L;
    m.omega_radps = k.omega_W;
    m.v_rel_mps = k.v_com_W + k.omega_W.cross(r) - v_c_W;
    const hydro::WebAddedMassLoad load = hydro::webAddedMassVelocityLoad(m);
    Wrench& w = ext_W[static_cast<std::size_t>(f.link)];
    const Vec3 F = load.velocityForce_N();
    w.force_N += F;
    w.moment_Nm += r.cross(F) + load.moment_Nm;
  }
}

void ExternalLoads::addAccelerationLoads(double t_s, const std::vector<dynamics::LinkKinematics>& links,
                                         std::vector<Wrench>& ext_W) const {
  if (!foot_masses_.empty()) {
    const Vec3 a_c_W = current_.acceleration_W(t_s);
    for (const Foot& f : foot_masses_) {
      const dynamics::LinkKinematics& k = links[static_cast<std::size_t>(f.link)];
      const Vec3 r = k.T_WL * f.geometry_L.centre_L - k.p_com_W;  // centre of mass -> web centre
      const Vec3 a_p = k.a_com_W + k.alpha_W.cross(r) + k.omega_W.cross(k.omega_W.cross(r));
      const Vec3 F = hydro::plateAddedMassForce(footAddedMass_kg(f, t_s), k.T_WL.linear() * f.geometry_L.normal_L, a_p - a_c_W);
      Wrench& w = ext_W[static_cast<std::size_t>(f.link)];
      w.force_N += F;
      w.moment_Nm += r.cross(F);
    }
  }
  for (const Buoyancy& b : buoyancy_) {
    if (b.link == 0) continue;
    const dynamics::LinkKinematics& k = links[static_cast<std::size_t>(b.link)];
    Wrench& w = ext_W[static_cast<std::size_t>(b.link)];
    w.force_N += b.force_W;
    w.moment_Nm += (k.T_WL * b.centre_L - k.p_com_W).cross(b.force_W);
  }
  // Limb weights are the recursion's gravity term (gravity_W()).
}

double ExternalLoads::footAddedMass_kg(const Foot& f, double t_s) const {
  return hydro::plateAddedMass_kg(density_kgm3_, f.web.area_m2(gait_, t_s));
}

ExternalLoads::WebMass ExternalLoads::footAddedMassAndRate(const Foot& f, double t_s) const {
  const double area_m2 = f.web.area_m2(gait_, t_s);
  WebMass out;
  out.mass_kg = hydro::plateAddedMass_kg(density_kgm3_, area_m2);
  if (foot_added_mass_whole_law_)
    out.rate_kgps = hydro::plateAddedMassRate_kgps(density_kgm3_, area_m2, f.web.areaRate_m2ps(gait_, t_s));
  return out;
}

Mat6 ExternalLoads::footAddedMassMatrix_W(double t_s, const std::vector<dynamics::LinkKinematics>& links,
                                          const Vec3& p_O_W) const {
  Mat6 M = Mat6::Zero();
  for (const Foot& f : foot_masses_) {
    const dynamics::LinkKinematics& k = links[static_cast<std::size_t>(f.link)];
    const Vec3 n = k.T_WL.linear() * f.geometry_L.normal_L;
    const Vec3 p = k.T_WL * f.geometry_L.centre_L - p_O_W;
    M += spatial::directedPointInertia(footAddedMass_kg(f, t_s), n, p);
  }
  return M;
}

ExternalLoads::BodyLoad ExternalLoads::bodyLoad(double t_s, const Mat3& R_WB, const Vec3& p_com_W, const Vec3& v_com_W,
                                                const Vec3& omega_W) const {
  BodyLoad out;
  const Vec3 a_c_B = hull_.accelerating_current ? Vec3(R_WB.transpose() * current_.acceleration_W(t_s)) : Vec3::Zero();
  const hydro::BodyHydroLoad load =
      hydro::hullLoad_B(hull_, R_WB.transpose() * (v_com_W - current_.velocity_W(t_s)), R_WB.transpose() * omega_W, a_c_B);
  out.cfd_extrapolated = load.extrapolated;
  const Wrench& body_B = load.wrench_B;
  out.wrench_W.force_N = R_WB * body_B.force_N + model_.links[0].inertial.mass_kg * gravity_W_;
  out.wrench_W.moment_Nm = R_WB * body_B.moment_Nm;
  const Vec3 p_root_W = p_com_W - R_WB * model_.links[0].inertial.com_L;
  for (const Buoyancy& b : buoyancy_) {
    if (b.link != 0) continue;
    out.wrench_W.force_N += b.force_W;
    out.wrench_W.moment_Nm += (p_root_W + R_WB * b.centre_L - p_com_W).cross(b.force_W);
  }
  return out;
}

}  // namespace castor::theory
