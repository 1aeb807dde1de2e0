#pragma once
// The limbs' velocity loads (webbed feet, 3-20, and limb segments, docs/physics.md §4.1 and §4.6)
// assembled link by link, in the shape of MuJoCo's engine_passive.c: each link's motion through
// the water is turned into the link's own frame once (linkFlow), every element's force law runs
// there on the element's local velocity (footLoad_L, limbDrag_L: pure functions of geometry and
// velocity in L), the elements' forces sum to one wrench in L, and that wrench is rotated into the
// world once and added to the link (LinkLoads::addWrenches_W).
//
// The reference's plugin and the theory's ExternalLoads both call LinkLoads; the theory's
// body-frame evaluation, which has every element's velocity in the body frame already, calls the
// same laws (plateForce at the blade elements of bladeElementCentre_L, segmentCrossFlowDrag along
// each limb segment). Nothing here knows Bullet: the frame L is whatever frame
// the geometry is given in (the plugin passes Bullet's principal frames, the theory URDF frames).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/hydro/foot_coefficients.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/limb_drag.hpp"

namespace castor::hydro {

/// The feet and limb segments of a robot, grouped by link: per step, one flow and one rotation
/// per link that carries any of them.
class LinkLoads {
 public:
  struct Foot {
    int link = -1;            // the link index addWrenches_W passes to state_of and writes
    FootGeometry geometry_L;  // in the frame of the link's state
    CoefficientLaw law;
  };
  struct Limb {
    int link = -1;
    LimbSegment segment_L;  // in the frame of the link's state
  };

  LinkLoads() = default;
  LinkLoads(std::vector<Foot> feet, std::vector<Limb> limbs, double rho_kgm3);

  /// Adds to wrench_W[link], for every link with a foot or a limb segment, their wrench, world
  /// frame: the force, and the moment about the reference point of the link's state. state_of(link)
  /// returns that state (a RigidState: the pose and velocity of the frame the geometry is in); it
  /// is called once per link and inlined, so callers convert their own link states without
  /// copying them all. area_m2[k] is foot k's web area now. foot_loads, if given, gets per foot
  /// its drag and lift, world frame, and the angle of attack at its centre (wrench_W left zero).
  /// Other links' entries of wrench_W are not touched.
  template <class StateOf>
  void addWrenches_W(const StateOf& state_of, const Vec3& v_current_W, const std::vector<double>& area_m2,
                     std::vector<Wrench>& wrench_W, std::vector<FootLoad>* foot_loads = nullptr) const {
    for (const LinkGroup& g : groups_) {
      const RigidState s = state_of(g.link);
      const LinkFlow flow = linkFlow(s, v_current_W);  // into L once
      Wrench w_L;                                      // about L's origin
      for (std::size_t k : g.feet) {
        const Foot& f = feet_[k];
        const FootLoad_L l = footLoad_L(f.geometry_L, flow, area_m2[k], rho_kgm3_, f.law);
        w_L += l.wrench_L;
        if (foot_loads) {
          FootLoad& report = (*foot_loads)[k];
          report.drag_N = s.R_WL * l.drag_L;
          report.lift_N = s.R_WL * l.lift_L;
          report.sin_alpha_centre = l.sin_alpha_centre;
        }
      }
      for (std::size_t k : g.limbs) w_L += limbDrag_L(limbs_[k].segment_L, flow, rho_kgm3_);
      wrench_W[g.link] += rotateWrench(s.R_WL, w_L);  // back into W once, onto the link
    }
  }

  /// No feet and no limb segments.
  bool empty() const { return groups_.empty(); }
  /// The links addWrenches_W reads and writes, ascending.
  std::vector<int> links() const;
  const std::vector<Foot>& feet() const { return feet_; }
  const std::vector<Limb>& limbs() const { return limbs_; }

 private:
  std::vector<Foot> feet_;
  std::vector<Limb> limbs_;
  double rho_kgm3_ = 1000.0;
  struct LinkGroup {
    std::size_t link = 0;
    std::vector<std::size_t> feet, limbs;  // indices into feet_, limbs_
  };
  std::vector<LinkGroup> groups_;  // by ascending link
};

}  // namespace castor::hydro
