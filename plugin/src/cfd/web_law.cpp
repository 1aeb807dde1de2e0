#include "castor/cfd/web_law.hpp"

#include <stdexcept>
#include <string>

#include "castor/hydro/foot_added_mass.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/web_added_mass.hpp"

namespace castor::cfd {

namespace {

WebLawLoad load(const scene::FootSpec& f, double rho, const WebPose& w, double inflow_mps, double A, double A_rate,
                const WebLawTerms& terms) {
  const Vec3 v_water_B(-inflow_mps, 0.0, 0.0);
  WebLawLoad out;
  out.t_s = w.t_s;
  if (terms.lift_drag) {
    const hydro::FootLoad l = hydro::footLoad(f.geometry, w.foot_link, v_water_B, A, rho, *terms.lift_drag);
    out.lift_drag_B_N = l.wrench_W.force_N;
    out.moment_hip_B_Nm += l.wrench_W.moment_Nm + (w.foot_link.p_WLo - w.p_BHo_m).cross(l.wrench_W.force_N);
  }
  if (terms.added_mass_factor != 0.0) {
    hydro::WebMotion m;
    m.added_mass_kg = terms.added_mass_factor * hydro::plateAddedMass_kg(rho, A);
    m.added_mass_rate_kgps = terms.added_mass_factor * hydro::plateAddedMassRate_kgps(rho, A, A_rate);
    m.n = w.R_BF.col(0);
    m.omega_radps = w.omega_radps;
    m.v_rel_mps = w.v_BFo_mps - v_water_B;
    m.a_rel_mps2 = w.a_BFo_mps2;  // the stream is uniform and steady
    const hydro::WebAddedMassLoad a = hydro::webAddedMassLoad(m);
    out.added_mass_B_N = terms.whole_added_mass_law ? a.force_N() : a.inertial_N;
    out.added_mass_moment_B_Nm = terms.whole_added_mass_law ? a.moment_Nm : Vec3::Zero();
    out.moment_hip_B_Nm += out.added_mass_moment_B_Nm + (w.p_BFo_m - w.p_BHo_m).cross(out.added_mass_B_N);
  }
  out.force_B_N = out.lift_drag_B_N + out.added_mass_B_N;
  return out;
}

}  // namespace

WebLawLoad castorWebLoad(const scene::Scene& sc, std::size_t foot, const WebPose& w, double inflow_mps, WebArea area) {
  if (foot >= sc.feet.size())
    throw std::invalid_argument("foot " + std::to_string(foot) + ": the scene has " + std::to_string(sc.feet.size()) + " feet");
  const scene::FootSpec& f = sc.feet[foot];
  const double A = area == WebArea::extended ? f.area_extended_m2 : w.area_m2;
  const double A_rate = area == WebArea::extended ? 0.0 : w.area_rate_m2ps;
  WebLawTerms terms;
  terms.lift_drag = sc.feet_forces ? &f.coefficients : nullptr;
  terms.added_mass_factor = sc.foot_added_mass ? 1.0 : 0.0;
  terms.whole_added_mass_law = sc.foot_added_mass_whole_law;
  return load(f, sc.density_kgm3, w, inflow_mps, A, A_rate, terms);
}

WebLawLoad webLoadWith(const scene::FootSpec& foot, double density_kgm3, const WebPose& w, double inflow_mps,
                       const WebLawTerms& terms) {
  const bool extended = terms.area == WebArea::extended;
  return load(foot, density_kgm3, w, inflow_mps, extended ? foot.area_extended_m2 : w.area_m2, extended ? 0.0 : w.area_rate_m2ps,
              terms);
}

}  // namespace castor::cfd
