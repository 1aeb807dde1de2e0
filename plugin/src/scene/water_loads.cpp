#include "castor/scene/water_loads.hpp"

namespace castor::scene {

hydro::WaterLoads waterLoads(const Scene& sc) {
  hydro::WaterLoads w;
  w.density_kgm3 = sc.density_kgm3;
  w.gravity_W = sc.gravity_W;
  w.current = sc.current;
  for (const FootSpec& f : sc.feet) {
    const hydro::WaterLoads::Foot foot{f.link, f.geometry, f.coefficients, {f.leg, f.area_contracted_m2, f.area_extended_m2}};
    if (sc.feet_forces) w.feet.push_back(foot);
    if (sc.foot_added_mass) w.webs.push_back(foot);
  }
  w.web_added_mass_whole_law = sc.foot_added_mass_whole_law;
  for (const LimbDragSpec& l : sc.limb_drag_segments) w.limbs.push_back({l.link, l.segment});  // empty without hydro.limb_drag
  if (sc.buoyancy)
    for (const LinkBuoyancy& b : sc.link_buoyancy)
      if (b.volume_m3 > 0.0) w.buoyancy.push_back({b.link, b.volume_m3, b.centre_L});
  w.hull.cfd_and_damping = sc.body_forces;
  w.hull.cfd = sc.body.cfd;
  w.hull.damping = sc.body.damping;
  w.hull.centre_of_pressure_L = sc.body.centre_of_pressure_L;
  w.hull.tow_force_B = sc.body.tow_force_B;
  if (sc.added_mass) w.hull.added_mass = sc.body.added_mass;
  w.hull.munk_moment = sc.munk_moment && sc.added_mass;
  return w;
}

}  // namespace castor::scene
