#pragma once
// Water for a btMultiBody you built yourself: per-link hydrodynamic specs (a webbed foot or fin,
// slender limb segments' cross-flow drag, the hull's CFD fit and damping, buoyancy) applied before
// every internal step of your world.
//
//   castor::WaterSpecs specs;
//   castor::LinkWater fin;
//   fin.link = 0;                                   // Bullet's index: -1 is the base
//   fin.foot = castor::FootWater{};                 // geometry, coefficient law, area
//   fin.foot->area_m2 = 0.01;
//   specs.links.push_back(fin);
//   auto water = castor::addWater(world, *multibody, specs);   // checked against the multibody
//
// Frames: every position and direction in a spec is in the link's Bullet frame (origin at its
// centre of mass, axes its principal axes: what btMultiBody integrates), world W z up
// (docs/physics.md §3). The force laws are those of docs/physics.md §4.1-4.4 and 4.6 (limb drag),
// assembled per link by the same hydro::LinkLoads and hydro::hullLoad_B as castor's own plugin.
// Not applied here:
// added mass (it has to be folded into the multibody's inertia, so castor::addToWorld, which
// builds the multibody, does it) and a joint drive.
//
// However the world is stepped, each internal step gets the water's loads once (see
// TickHooks::keepForcesPerStep); an internal step longer than the hulls' damping is stable for
// (at specs.max_speed_mps) is refused with an InputError from stepSimulation.

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/hydro/body_load.hpp"
#include "castor/hydro/current.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/limb_drag.hpp"
#include "castor/hydro/link_loads.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene.hpp"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace castor {

namespace reference {
class TickHooks;
}

/// A CFD fit with every coefficient zero: no force.
inline hydro::CfdFit noCfdFit() {
  hydro::CfdFit none;
  none.x = none.y = none.z = {0.0, 0.0, 0.0};
  return none;
}

/// A flat plate on a link: lift and drag of docs/physics.md §4.1.
struct FootWater {
  hydro::FootGeometry geometry;                        // link frame (centre, axis, normal, length, blade elements)
  hydro::CoefficientLaw law;                           // flat_plate by default
  double area_m2 = 0.0;                                // plate area, used when area_schedule_m2 is empty
  std::function<double(double t_s)> area_schedule_m2;  // plate area at time t (a web that opens)
};

/// The hull's CFD fit, damping and tow force (docs/physics.md §4.2), for the link's velocity
/// relative to the water in the link's axes. None of them by default: a hull of your own gets the
/// beaver's CFD fit only if you give it (cfd = hydro::CfdFit{}), or its own.
struct HullWater {
  hydro::CfdFit cfd = noCfdFit();
  hydro::HullDamping damping;
  Vec3 centre_of_pressure = Vec3::Zero();  // link frame, m
  Vec3 tow_force_N = Vec3::Zero();         // link axes, at the centre of mass
};

struct LinkWater {
  int link = -2;     // Bullet's link index, -1 for the base (required)
  std::string name;  // for messages; "" names it by index
  /// If given, the multibody's mass of this link must equal it (a spec meant for another link or
  /// another robot is caught).
  double mass_kg = std::numeric_limits<double>::quiet_NaN();
  double volume_m3 = 0.0;                  // displaced volume: buoyancy rho V at centre_of_buoyancy
  Vec3 centre_of_buoyancy = Vec3::Zero();  // link frame, m
  std::optional<FootWater> foot;
  std::optional<HullWater> hull;
  /// Slender segments on the link (a limb's thigh or calf): cross-flow drag, strip by strip
  /// (docs/physics.md §4.6), link frame.
  std::vector<hydro::LimbSegment> limbs;
};

struct WaterSpecs {
  double density_kgm3 = 1000.0;
  hydro::Current current;        // world frame
  std::vector<LinkWater> links;  // at most one entry per link
  /// The speeds through the water up to which the world's step is kept stable: the hull's
  /// quadratic damping and CFD drag, applied explicitly, stiffen with speed (step_stability.hpp).
  /// A scene's are its limits.max_speed and limits.max_angular_speed.
  double max_speed_mps = 20.0;
  double max_angular_speed_radps = 200.0;
};

/// Specs read from a scene's [feet], [limb_drag], [body] and [links] tables, matched to `multibody`'s links by
/// name: the names in `bullet_index` (URDF link name -> Bullet index, -1 the base) or, if it is
/// empty, the multibody's own link names (btMultiBody::getBaseName, m_linkName, as Bullet's URDF
/// importer sets them). Each link's mass is taken from the scene's URDF, so addWater checks it.
/// The scene's geometry is in URDF link frames; it is moved to the centre of mass, which needs
/// each such link's URDF inertia to be diagonal in its link frame. InputError if a link is not
/// found, an inertia is not diagonal, or the scene asks for added mass.
WaterSpecs waterSpecsFromScene(const scene::Scene& scene, const btMultiBody& multibody,
                               const std::map<std::string, int>& bullet_index = {});

/// The longest internal step `specs`' explicit hull loads are stable for on `multibody` (each
/// hull axis's damping and CFD drag at the specs' speed limits on its link's own mass or principal
/// inertia, reference::dampingStepLimit_s), with what sets it; infinity without such loads. The
/// feet's and limb segments' drag are not in it: the inertia they act on depends on the joints.
reference::StepLimit waterStepLimit(const btMultiBody& multibody, const WaterSpecs& specs);

class Water {
 public:
  /// Prefer addWater. Throws InputError naming the argument at fault.
  Water(btMultiBodyDynamicsWorld& world, btMultiBody& multibody, WaterSpecs specs);
  /// Removes its hook from the world; the multibody stays yours.
  ~Water();
  Water(const Water&) = delete;
  Water& operator=(const Water&) = delete;

  /// Computes and applies the water's wrenches for a step starting at t_s (the hook calls it).
  void apply(double t_s);
  /// Last applied wrench per spec (same order as specs.links), force at the link's centre of
  /// mass and moment about it, world frame.
  const std::vector<Wrench>& wrenches_W() const { return wrench_W_; }
  const WaterSpecs& specs() const { return specs_; }
  /// Simulated time since the water was added, s (the world's internal steps it has seen).
  double time() const;

 private:
  btMultiBodyDynamicsWorld& world_;
  btMultiBody& mb_;
  WaterSpecs specs_;
  hydro::LinkLoads link_loads_;                     // the feet and limb segments, indexed by spec
  std::vector<double> foot_area_m2_;                // per foot of link_loads_, now
  std::vector<std::size_t> foot_spec_;              // the spec of each foot of link_loads_
  std::vector<hydro::HullLoadParams> hull_params_;  // per spec (unused without a hull)
  std::vector<RigidState> states_;                  // per spec: its link's frame now
  std::vector<Wrench> wrench_W_;
  struct Scratch;  // link velocities from Bullet, per step
  std::unique_ptr<Scratch> scratch_;
  std::unique_ptr<reference::TickHooks> hooks_;
};

/// Adds `specs`' water to `multibody`, which must already be in `world`. Checks every spec
/// against the multibody: link indices in range and not repeated, masses where given, volumes,
/// areas, unit normals and axes, positive segment sizes, non-negative damping and drag; and the
/// world's last fixed step, if it has taken one, against waterStepLimit.
std::unique_ptr<Water> addWater(btMultiBodyDynamicsWorld& world, btMultiBody& multibody, WaterSpecs specs);

}  // namespace castor
