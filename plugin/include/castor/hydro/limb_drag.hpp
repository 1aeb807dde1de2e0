#pragma once
// Cross-flow (Morison) drag of a slender limb segment, strip by strip (docs/physics.md §4.6):
//   dF = -1/2 rho C_D d |v_n| v_n ds
// v_n the strip's velocity relative to the water normal to the segment axis, d the diameter,
// C_D of a circular cylinder in cross flow (about 1.0-1.2 for Reynolds numbers 1e3-1e5,
// Hoerner 1965, Fluid-Dynamic Drag, ch. 3; the independence principle: only the normal
// component counts). The axial, skin-friction part is left out (small for these segments).
// Each strip is evaluated at its own centre with its own velocity.

#include <algorithm>
#include <cmath>

#include "castor/core/types.hpp"
#include "castor/hydro/link_flow.hpp"
#include "castor/hydro/link_geometry.hpp"

namespace castor::hydro {

/// Cross-flow drag on one strip: e the unit axis, half_rho_cd_d_ds = 1/2 rho C_D d ds (kg/m).
inline Vec3 crossFlowStripForce(const Vec3& v_rel, const Vec3& e, double half_rho_cd_d_ds) {
  const Vec3 v_n = v_rel - e.dot(v_rel) * e;
  return (-half_rho_cd_d_ds * v_n.norm()) * v_n;
}

/// Centre of strip i of n along a segment of length L from its start, m.
inline double stripCentre(int i, int n, double length_m) { return (i + 0.5) * length_m / n; }

/// Centre of strip i of n of a limb segment, frame L.
inline Vec3 stripCentre_L(const LimbSegment& seg, int i, int n) {
  return seg.start_L + stripCentre(i, n, seg.length_m) * seg.axis_L;
}

/// 1/2 rho C_D d ds of one of the segment's strips, kg/m (crossFlowStripForce's factor).
inline double stripDragFactor(const LimbSegment& seg, double rho_kgm3) {
  return 0.5 * rho_kgm3 * seg.drag_coefficient * seg.diameter_m * seg.length_m / std::max(1, seg.strips);
}

/// limbDrag in the link frame: force and moment about L's origin, frame L.
[[gnu::always_inline]] inline Wrench limbDrag_L(const LimbSegment& seg, const LinkFlow& flow, double rho_kgm3) {
  Wrench out;
  const int n = std::max(1, seg.strips);
  const double k = stripDragFactor(seg, rho_kgm3);
  for (int i = 0; i < n; ++i) {
    const Vec3 r_L = stripCentre_L(seg, i, n);
    const Vec3 f = crossFlowStripForce(pointFlow_L(flow, r_L), seg.axis_L, k);
    out.force_N += f;
    out.moment_Nm += r_L.cross(f);
  }
  return out;
}

/// The segment's cross-flow drag on a link at `state`, world frame, moment about the state's
/// reference point: limbDrag_L turned into W.
inline Wrench limbDrag(const LimbSegment& seg, const RigidState& state, const Vec3& v_current_W, double rho_kgm3) {
  return rotateWrench(state.R_WL, limbDrag_L(seg, linkFlow(state, v_current_W), rho_kgm3));
}

}  // namespace castor::hydro
