#pragma once
// Quasi-steady lift and drag on the webbed foot: the textbook form of the paper's (3-20).
//   drag  F_D = 1/2 rho C_D(alpha) A |v_rel|^2, opposite v_rel
//   lift  F_L = 1/2 rho C_L(alpha) A |v_rel|^2, perpendicular to v_rel, in the plane of v_rel and
//         the foot normal, on the side away from the normal's downstream face
// with v_rel = v_foot - v_current and alpha the angle between the foot plane and v_rel.
// For the flat plate the sum is normal to the plate: -rho A |v_rel| (n.v_rel) n (C_N = 2 sin alpha).

#include <algorithm>
#include <cmath>

#include "castor/core/types.hpp"
#include "castor/hydro/foot_coefficients.hpp"
#include "castor/hydro/link_geometry.hpp"
#include "castor/hydro/link_flow.hpp"

namespace castor::hydro {

struct PlateForce {
  Vec3 drag_N = Vec3::Zero();  // world frame
  Vec3 lift_N = Vec3::Zero();  // world frame
  double sin_alpha = 0.0;      // sine of the angle of attack, [0, 1]
  /// Angle of attack, [0, pi/2]; computed on request, the force itself needs only its sine.
  double alpha_rad() const { return std::asin(sin_alpha); }
};

struct FootLoad {
  Wrench wrench_W;             // force and moment about the state's reference point, world frame
  Vec3 drag_N = Vec3::Zero();  // summed over elements, world frame
  Vec3 lift_N = Vec3::Zero();
  double sin_alpha_centre = 0.0;  // sine of the angle of attack at the foot centre, [0, 1]
};

// plateForce and footLoad_L are defined in line, and forced to be (GCC otherwise calls them): they
// run every step, and called out of line they hand their results back through memory
// (BM_PluginForces in benchmarks/README.md measures the plugin's call).

/// Force on one flat element of area `area_m2` with unit normal `n_W`, moving at `v_rel_W`
/// through water of density `rho_kgm3`. Zero at zero relative speed.
[[gnu::always_inline]] inline PlateForce plateForce(const Vec3& v_rel_W, const Vec3& n_W, double area_m2, double rho_kgm3,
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
  const PlateCoefficients c = plateCoefficientsAtSine(law, sin_alpha);
  out.drag_N = (-q_A * c.drag) * e_v;
  out.lift_N = (q_A * c.lift_per_cos) * l;
  return out;
}

/// Centre of blade element i of n: n strips of equal area along the foot's axis, centred on the
/// foot centre (the centre itself for n = 1), frame L.
inline Vec3 bladeElementCentre_L(const FootGeometry& foot, int i, int n) {
  const double s = (i + 0.5 - 0.5 * n) * (foot.length_m / n);  // along the axis from the centre, m
  return foot.centre_L + s * foot.axis_L;
}

/// FootLoad in the link frame L: moment about L's origin.
struct FootLoad_L {
  Wrench wrench_L;
  Vec3 drag_L = Vec3::Zero();     // summed over elements, N
  Vec3 lift_L = Vec3::Zero();     // N
  double sin_alpha_centre = 0.0;  // sine of the angle of attack at the foot centre, [0, 1]
};

/// footLoad in the link frame: every blade element's plateForce at its own local velocity.
[[gnu::always_inline]] inline FootLoad_L footLoad_L(const FootGeometry& foot, const LinkFlow& flow, double area_m2,
                                                    double rho_kgm3, const CoefficientLaw& law) {
  FootLoad_L out;
  const int n = std::max(1, foot.blade_elements);
  const double dA = area_m2 / n;
  for (int i = 0; i < n; ++i) {
    const Vec3 r_L = bladeElementCentre_L(foot, i, n);
    const PlateForce f = plateForce(pointFlow_L(flow, r_L), foot.normal_L, dA, rho_kgm3, law);
    // The single element sits at the centre: its angle of attack is the centre's.
    if (n == 1) out.sin_alpha_centre = f.sin_alpha;
    const Vec3 force_L = f.drag_N + f.lift_N;
    out.wrench_L.force_N += force_L;
    out.wrench_L.moment_Nm += r_L.cross(force_L);
    out.drag_L += f.drag_N;
    out.lift_L += f.lift_N;
  }
  if (n > 1) {
    const Vec3 v_rel_c = pointFlow_L(flow, foot.centre_L);
    const double speed = v_rel_c.norm();
    out.sin_alpha_centre = speed > 0.0 ? std::min(1.0, std::abs(foot.normal_L.dot(v_rel_c)) / speed) : 0.0;
  }
  return out;
}

/// The foot's load on a link at `state` (the frame its geometry is in), world frame, moment about
/// the state's reference point: footLoad_L turned into W.
[[gnu::always_inline]] inline FootLoad footLoad(const FootGeometry& foot, const RigidState& state, const Vec3& v_current_W,
                                                double area_m2, double rho_kgm3, const CoefficientLaw& law) {
  const FootLoad_L l = footLoad_L(foot, linkFlow(state, v_current_W), area_m2, rho_kgm3, law);
  FootLoad out;
  out.wrench_W = rotateWrench(state.R_WL, l.wrench_L);
  out.drag_N = state.R_WL * l.drag_L;
  out.lift_N = state.R_WL * l.lift_L;
  out.sin_alpha_centre = l.sin_alpha_centre;
  return out;
}

}  // namespace castor::hydro
