#include "castor/hydro/body_load.hpp"

namespace castor::hydro {

BodyHydroLoad bodyHydroLoad(const BodyHydroParams& params, const Vec6& nu_rel_B) {
  BodyHydroLoad out;
  // The fit is a function of the forward speed through the water at the centre of pressure.
  const Vec3 v_cop_B = nu_rel_B.head<3>() + Vec3(nu_rel_B.tail<3>()).cross(params.r_cop_B);
  const CfdForce cfd = bodyCfdForce(params.cfd, v_cop_B.x());
  out.cfd_force_B = cfd.force_B;
  out.extrapolated = cfd.extrapolated;
  const Vec6 damp = hullDampingWrench(params.damping, nu_rel_B);
  out.wrench_B.force_N = cfd.force_B + damp.head<3>();
  out.wrench_B.moment_Nm = params.r_cop_B.cross(cfd.force_B) + damp.tail<3>();
  return out;
}

}  // namespace castor::hydro
