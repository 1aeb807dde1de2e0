#include "castor/cfd/web_law.hpp"

#include <stdexcept>
#include <string>

#include "castor/hydro/foot_added_mass.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/web_added_mass.hpp"

namespace castor::cfd {

WebLawLoad castorWebLoad(const scene::Scene& sc, std::size_t foot, const WebPose& w, double inflow_mps, WebArea area) {
  if (foot >= sc.feet.size())
    throw std::invalid_argument("foot " + std::to_string(foot) + ": the scene has " + std::to_string(sc.feet.size()) + " feet");
  const scene::FootSpec& f = sc.feet[foot];
  const Vec3 v_water_B(-inflow_mps, 0.0, 0.0);
  const double A = area == WebArea::extended ? f.area_extended_m2 : w.area_m2;
  const double A_rate = area == WebArea::extended ? 0.0 : w.area_rate_m2ps;
  WebLawLoad out;
  out.t_s = w.t_s;
  if (sc.feet_forces) {
    const hydro::FootLoad l = hydro::footLoad(f.geometry, w.foot_link, v_water_B, A, sc.density_kgm3, f.coefficients);
    out.lift_drag_B_N = l.wrench_W.force_N;
    out.moment_hip_B_Nm += l.wrench_W.moment_Nm + (w.foot_link.p_WLo - w.p_BHo_m).cross(l.wrench_W.force_N);
  }
  if (sc.foot_added_mass) {
    hydro::WebMotion m;
    m.added_mass_kg = hydro::plateAddedMass_kg(sc.density_kgm3, A);
    m.added_mass_rate_kgps = hydro::plateAddedMassRate_kgps(sc.density_kgm3, A, A_rate);
    m.n = w.R_BF.col(0);
    m.omega_radps = w.omega_radps;
    m.v_rel_mps = w.v_BFo_mps - v_water_B;
    m.a_rel_mps2 = w.a_BFo_mps2;  // the stream is uniform and steady
    const hydro::WebAddedMassLoad a = hydro::webAddedMassLoad(m);
    out.added_mass_B_N = sc.foot_added_mass_whole_law ? a.force_N() : a.inertial_N;
    out.added_mass_moment_B_Nm = sc.foot_added_mass_whole_law ? a.moment_Nm : Vec3::Zero();
    out.moment_hip_B_Nm += out.added_mass_moment_B_Nm + (w.p_BFo_m - w.p_BHo_m).cross(out.added_mass_B_N);
  }
  out.force_B_N = out.lift_drag_B_N + out.added_mass_B_N;
  return out;
}

}  // namespace castor::cfd
