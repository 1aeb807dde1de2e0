#include "castor/hydro/water_loads.hpp"

namespace castor::hydro {

double WaterLoads::hullVolume_m3() const {
  double v = 0.0;
  for (const Buoyancy& b : buoyancy)
    if (b.link == 0) v += b.volume_m3;
  return v;
}

HullLoadParams WaterLoads::hullParams(const Vec3& com_L) const {
  HullLoadParams p;
  p.cfd_and_damping = hull.cfd_and_damping;
  p.body.cfd = hull.cfd;
  p.body.damping = hull.damping;
  p.body.r_cop_B = hull.centre_of_pressure_L - com_L;
  p.munk_moment = hull.munk_moment;
  p.added_mass_trans_kg = hull.added_mass.head<3>();
  p.tow_force_B = hull.tow_force_B;
  p.accelerating_current = !current.isSteady();
  p.rho_kgm3 = density_kgm3;
  p.volume_m3 = hullVolume_m3();
  return p;
}

}  // namespace castor::hydro
