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
  const Vec3 e_v = v_rel_W / speed;
  // Orient the normal to face downstream (n_s . v >= 0): the plate is two-sided.
  const double nv = n_W.dot(e_v);
  const Vec3 n_s = nv >= 0.0 ? n_W : Vec3(-n_W);
  const double sin_alpha = std::min(1.0, std::abs(nv));
  out.sin_alpha = sin_alpha;
  const FootCoefficients c = evaluateAtSine(law, sin_alpha);
  const double q_A = 0.5 * rho_kgm3 * speed2 * area_m2;  // dynamic pressure times area, N
  out.drag_N = -q_A * c.drag * e_v;
  // Lift direction: the part of -n_s normal to the flow; its length is cos(alpha).
  const Vec3 l = -n_s + sin_alpha * e_v;
  const double l_norm = l.norm();
  if (l_norm > 1e-12) out.lift_N = q_A * c.lift * (l / l_norm);
  return out;
}

FootLoad footLoad(const FootGeometry& foot, const RigidState& state, const Vec3& v_current_W,
                  double area_m2, double rho_kgm3, const CoefficientLaw& law) {
  FootLoad out;
  const int n = std::max(1, foot.blade_elements);
  const Vec3 n_W = state.R_WL * foot.normal_L;
  const double dA = area_m2 / n;
  Vec3 v_rel_c;  // relative velocity at the foot centre, for the reported angle of attack
  for (int i = 0; i < n; ++i) {
    // Element centres spread evenly over the length, centred on the foot centre.
    const double s = ((i + 0.5) / n - 0.5) * foot.length_m;
    const Vec3 r_L = foot.centre_L + s * foot.axis_L;
    const Vec3 r_W = state.R_WL * r_L;
    const Vec3 v_rel = state.v_W + state.omega_W.cross(r_W) - v_current_W;  // RigidState::pointVelocity_W
    if (n == 1) v_rel_c = v_rel;  // the single element sits at the centre (s = 0)
    const PlateForce f = plateForce(v_rel, n_W, dA, rho_kgm3, law);
    const Vec3 force = f.drag_N + f.lift_N;
    out.wrench_W.force_N += force;
    out.wrench_W.moment_Nm += r_W.cross(force);
    out.drag_N += f.drag_N;
    out.lift_N += f.lift_N;
  }
  if (n > 1) v_rel_c = state.pointVelocity_W(foot.centre_L) - v_current_W;
  const double speed = v_rel_c.norm();
  out.sin_alpha_centre = speed > 0.0 ? std::min(1.0, std::abs(n_W.dot(v_rel_c)) / speed) : 0.0;
  return out;
}

}  // namespace castor::hydro
