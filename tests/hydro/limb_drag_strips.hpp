#pragma once
// Test oracle: the limbs' cross-flow drag summed over n equal strips, each at its own centre's
// velocity (what hydro::limbDrag_L computed before it integrated exactly). The midpoint rule
// converges to the exact integral as 1/n^2 where v_n does not vanish on the segment.

#include "castor/hydro/limb_drag.hpp"

namespace castor::hydro::oracle {

/// The law on one strip: e the unit axis, half_rho_cd_d_ds = 1/2 rho C_D d ds (kg/m).
inline Vec3 crossFlowStripForce(const Vec3& v_rel, const Vec3& e, double half_rho_cd_d_ds) {
  const Vec3 v_n = v_rel - e.dot(v_rel) * e;
  return (-half_rho_cd_d_ds * v_n.norm()) * v_n;
}

/// Force and moment about L's origin, frame L, from n midpoint strips.
inline Wrench limbDragStripSum_L(const LimbSegment& seg, const LinkFlow& flow, double rho_kgm3, int n) {
  Wrench out;
  const double k = crossFlowDragFactor(seg, rho_kgm3) * seg.length_m / n;
  for (int i = 0; i < n; ++i) {
    const Vec3 r_L = seg.start_L + ((i + 0.5) * seg.length_m / n) * seg.axis_L;
    const Vec3 f = crossFlowStripForce(pointFlow_L(flow, r_L), seg.axis_L, k);
    out.force_N += f;
    out.moment_Nm += r_L.cross(f);
  }
  return out;
}

/// The same, world frame, moment about the state's reference point.
inline Wrench limbDragStripSum(const LimbSegment& seg, const RigidState& state, const Vec3& v_current_W, double rho_kgm3, int n) {
  return rotateWrench(state.R_WL, limbDragStripSum_L(seg, linkFlow(state, v_current_W), rho_kgm3, n));
}

}  // namespace castor::hydro::oracle
