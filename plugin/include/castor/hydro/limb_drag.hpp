#pragma once
// Cross-flow (Morison) drag of a slender limb segment (docs/physics.md §4.6):
//   dF = -1/2 rho C_D d |v_n| v_n ds
// v_n the velocity relative to the water normal to the segment axis at distance s along it, d the
// diameter, C_D of a circular cylinder in cross flow (about 1.0-1.2 for Reynolds numbers
// 1e3-1e5, Hoerner 1965, Fluid-Dynamic Drag, ch. 3; the independence principle: only the normal
// component counts). The axial, skin-friction part is left out (small for these segments).
// On a rigid straight segment in a uniform current v_n is linear in s, and the force and its
// moment are the exact integrals of cross_flow_integral.hpp, not a sum over strips.

#include "castor/core/types.hpp"
#include "castor/hydro/cross_flow_integral.hpp"
#include "castor/hydro/link_flow.hpp"
#include "castor/hydro/link_geometry.hpp"

namespace castor::hydro {

/// 1/2 rho C_D d, kg/m^2: the law's factor per unit length and per (m/s)^2.
inline double crossFlowDragFactor(const LimbSegment& seg, double rho_kgm3) {
  return 0.5 * rho_kgm3 * seg.drag_coefficient * seg.diameter_m;
}

/// The cross-flow drag of a straight segment from its start along the unit axis e, of length L,
/// whose start moves at v0 relative to the water and whose points at s move at v0 + s dv_ds
/// (dv_ds = omega x e for a rigid segment), k = 1/2 rho C_D d: force, and moment about the start.
struct SegmentDrag {
  Vec3 force_N = Vec3::Zero();
  Vec3 moment_start_Nm = Vec3::Zero();
};
/// The parts of v0 and dv_ds normal to e (a and b of cross_flow_integral.hpp) ...
inline Vec3 normalPart(const Vec3& v, const Vec3& e) { return v - e.dot(v) * e; }
/// ... and the drag from their integrals.
inline SegmentDrag segmentDragFromIntegrals(const CrossFlowIntegrals& in, const Vec3& e, double k_kgm2) {
  return {-k_kgm2 * in.i0, e.cross(-k_kgm2 * in.i1)};
}
[[gnu::always_inline]] inline SegmentDrag segmentCrossFlowDrag(const Vec3& v0, const Vec3& dv_ds, const Vec3& e, double length_m,
                                                               double k_kgm2) {
  return segmentDragFromIntegrals(crossFlowIntegrals(normalPart(v0, e), normalPart(dv_ds, e), length_m), e, k_kgm2);
}

/// limbDrag in the link frame: force and moment about L's origin, frame L.
[[gnu::always_inline]] inline Wrench limbDrag_L(const LimbSegment& seg, const LinkFlow& flow, double rho_kgm3) {
  const SegmentDrag d = segmentCrossFlowDrag(pointFlow_L(flow, seg.start_L), flow.omega_L.cross(seg.axis_L), seg.axis_L,
                                             seg.length_m, crossFlowDragFactor(seg, rho_kgm3));
  return {d.force_N, d.moment_start_Nm + seg.start_L.cross(d.force_N)};
}

/// The segment's cross-flow drag on a link at `state`, world frame, moment about the state's
/// reference point: limbDrag_L turned into W.
inline Wrench limbDrag(const LimbSegment& seg, const RigidState& state, const Vec3& v_current_W, double rho_kgm3) {
  return rotateWrench(state.R_WL, limbDrag_L(seg, linkFlow(state, v_current_W), rho_kgm3));
}

}  // namespace castor::hydro
