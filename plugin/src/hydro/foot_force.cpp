#include "castor/hydro/foot_force.hpp"

#include <algorithm>
#include <cmath>

namespace castor::hydro {

PlateForce plateForce(const Vec3& v_rel_W, const Vec3& n_W, double area_m2, double rho_kgm3,
                      const CoefficientLaw& law) {
  PlateForce out;
  const double speed2 = v_rel_W.squaredNorm();
  if (speed2 == 0.0) return out;
  const double speed = std::sqrt(speed2);
  const Vec3 e_v = v_rel_W * (1.0 / speed);
  // Orient the normal to face downstream (n_s . v >= 0): the plate is two-sided.
  const double nv = n_W.dot(e_v);
  const Vec3 n_s = nv >= 0.0 ? n_W : Vec3(-n_W);
  const double sin_alpha = std::min(1.0, std::abs(nv));
  out.sin_alpha = sin_alpha;
  const double q_A = 0.5 * rho_kgm3 * speed2 * area_m2;  // dynamic pressure times area, N
  // Lift direction: the part of -n_s normal to the flow. Both are unit vectors and
  // n_s . e_v = sin(alpha), so its length is cos(alpha).
  const Vec3 l = -n_s + sin_alpha * e_v;
  if (law.model == CoefficientModel::flat_plate) {
    // C_D = 2 sin^2(alpha) and C_L / cos(alpha) = 2 sin(alpha): the flat plate needs neither
    // the cosine nor a division (the same law as flatPlateCoefficientsFromSine).
    out.drag_N = (-2.0 * q_A * sin_alpha * sin_alpha) * e_v;
    out.lift_N = (2.0 * q_A * sin_alpha) * l;
    return out;
  }
  const FootCoefficients c = evaluateAtSine(law, sin_alpha);
  out.drag_N = -q_A * c.drag * e_v;
  const double cos_alpha = std::sqrt(std::max(0.0, (1.0 - sin_alpha) * (1.0 + sin_alpha)));
  if (cos_alpha > 1e-12) out.lift_N = (q_A * c.lift / cos_alpha) * l;
  return out;
}

FootLoad footLoad(const FootGeometry& foot, const RigidState& state, const Vec3& v_current_W,
                  double area_m2, double rho_kgm3, const CoefficientLaw& law) {
  FootLoad out;
  const int n = std::max(1, foot.blade_elements);
  const Vec3 n_W = state.R_WL * foot.normal_L;
  const Vec3 centre_W = state.R_WL * foot.centre_L;  // reference point -> foot centre
  const Vec3 axis_W = n > 1 ? Vec3(state.R_WL * foot.axis_L) : Vec3::Zero();  // a single element needs no axis
  const Vec3 v_ref_rel_W = state.v_W - v_current_W;  // reference point, relative to the water
  const double dA = area_m2 / n;
  const double ds = foot.length_m / n;  // element length, m
  for (int i = 0; i < n; ++i) {
    // Element centres spread evenly over the length, centred on the foot centre (s = 0 for n = 1).
    const double s = (i + 0.5 - 0.5 * n) * ds;
    const Vec3 r_W = centre_W + s * axis_W;
    const Vec3 v_rel = v_ref_rel_W + state.omega_W.cross(r_W);  // RigidState::pointVelocity_W
    const PlateForce f = plateForce(v_rel, n_W, dA, rho_kgm3, law);
    // The single element sits at the centre (s = 0): its angle of attack is the centre's.
    if (n == 1) out.sin_alpha_centre = f.sin_alpha;
    const Vec3 force = f.drag_N + f.lift_N;
    out.wrench_W.force_N += force;
    out.wrench_W.moment_Nm += r_W.cross(force);
    out.drag_N += f.drag_N;
    out.lift_N += f.lift_N;
  }
  if (n > 1) {
    const Vec3 v_rel_c = v_ref_rel_W + state.omega_W.cross(centre_W);
    const double speed = v_rel_c.norm();
    out.sin_alpha_centre = speed > 0.0 ? std::min(1.0, std::abs(n_W.dot(v_rel_c)) / speed) : 0.0;
  }
  return out;
}

}  // namespace castor::hydro
