#pragma once
// What the water puts on a robot, as one value both simulators build their loads from: the feet
// (lift and drag, 3-20), the limb segments (cross-flow drag), the webs with added mass, each
// link's buoyancy and the hull (CFD fit, damping, tow, added mass, Munk wrench), per robot model
// link, every position and direction in that link's URDF frame. castor::scene::waterLoads makes
// it from a scene; the theory's ExternalLoads applies it as given (with the theory's own
// simplifications on top), the reference's Bullet water (castor/reference/water.hpp) after
// moving it into Bullet's link frames.

#include <vector>

#include "castor/core/types.hpp"
#include "castor/gait/gait.hpp"
#include "castor/hydro/body_cfd_fit.hpp"
#include "castor/hydro/body_load.hpp"
#include "castor/hydro/current.hpp"
#include "castor/hydro/foot_coefficients.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/hull_damping.hpp"
#include "castor/hydro/limb_drag.hpp"

namespace castor::hydro {

/// A web's area over time (docs/physics.md §1): its leg's web extension in the gait, between the
/// contracted and the extended area.
struct WebSchedule {
  int leg = 0;  // whose web extension it follows
  double area_contracted_m2 = 0.0, area_extended_m2 = 0.0;
  /// The web's area at t_s under `gait`: the one place a web's area is computed.
  double area_m2(const gait::Gait& gait, double t_s) const {
    return gait::webArea(area_contracted_m2, area_extended_m2, gait.webExtension(leg, t_s));
  }
  /// Its analytic rate, m^2/s (the webs' added-mass rate, hydro/web_added_mass.hpp).
  double areaRate_m2ps(const gait::Gait& gait, double t_s) const {
    return gait::webAreaRate(area_contracted_m2, area_extended_m2, gait.web(leg, t_s).rate_ps);
  }
};

struct WaterLoads {
  double density_kgm3 = 1000.0;
  Vec3 gravity_W = Vec3(0, 0, -9.81);  // what buoyancy opposes
  Current current;                     // world frame

  /// A webbed foot: a flat plate whose area follows the gait.
  struct Foot {
    int link = -1;            // robot model link index
    FootGeometry geometry_L;  // URDF link frame
    CoefficientLaw law;
    WebSchedule web;
  };
  std::vector<Foot> feet;  // lift and drag (3-20)
  /// Webs with added mass normal to the web (hydro/foot_added_mass.hpp): the same webs as feet,
  /// present on their own switch (their law is not used).
  std::vector<Foot> webs;
  /// The webs' added mass as the whole law -d/dt(M_A v_r) with the web's moment
  /// (hydro/web_added_mass.hpp); false: its acceleration part -M_A a_r alone (scene
  /// hydro.foot_added_mass_law = "acceleration_only").
  bool web_added_mass_whole_law = true;
  struct Limb {
    int link = -1;
    LimbSegment segment_L;  // URDF link frame
  };
  std::vector<Limb> limbs;  // cross-flow drag, strip by strip (docs/physics.md §4.6)
  struct Buoyancy {
    int link = -1;
    double volume_m3 = 0.0;
    Vec3 centre_L = Vec3::Zero();  // centre of buoyancy, URDF link frame
  };
  std::vector<Buoyancy> buoyancy;  // links with a displaced volume

  /// The hull: the root link (model link 0), its axes the root's URDF frame's (body axes B).
  struct Hull {
    bool cfd_and_damping = false;  // the CFD fit and the hull damping
    CfdFit cfd;
    HullDamping damping;
    Vec3 centre_of_pressure_L = Vec3::Zero();  // root link frame, where the CFD force acts
    Vec3 tow_force_B = Vec3::Zero();           // N, body axes, at the centre of mass
    Vec6 added_mass = Vec6::Zero();            // [kg x3, kg m^2 x3], body axes; zero: none
    bool munk_moment = false;                  // the added mass's Munk wrench
  } hull;

  /// The root link's displaced volume (the hull's share of an accelerating current's push).
  double hullVolume_m3() const;
  /// The hull's loads for hydro::hullLoad_B, with the centre of pressure relative to the root's
  /// centre of mass com_L (root link frame).
  HullLoadParams hullParams(const Vec3& com_L) const;
};

}  // namespace castor::hydro
