#pragma once
// The water on a btMultiBody: per-link hydrodynamic specs (a webbed foot or fin, slender limb
// segments' cross-flow drag, the hull's CFD fit, damping, tow force and added mass, buoyancy)
// whose loads are applied before every internal step of the world. The one Bullet-side water:
// castor's own robot gets it from castor::addToWorld (castor/reference/swimmer.hpp), a multibody
// you built yourself from castor::addWater.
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
// centre of mass, axes its principal axes: what btMultiBody integrates), except a hull's, which
// are in the hull's own axes (HullWater::R_LH), world W z up (docs/physics.md §3). The force laws
// are those of docs/physics.md §4.1-4.4 and 4.6, assembled per link by hydro::LinkLoads (feet,
// limbs) and hydro::hullLoad_B (hull), as the theory assembles them.
//
// However the world is stepped, each internal step gets the water's loads once (see
// TickHooks::keepForcesPerStep); an internal step longer than the hulls' explicit loads are
// stable for (waterStepLimit) is refused with an InputError from stepSimulation.
//
// Not applied to a multibody of yours: the webs' added mass (its lagged form needs a
// counter-inertia computed from the robot model and the gait, which castor::addToWorld folds into
// the robot it builds) and a joint drive. An accelerating current pushes a hull with
// (rho V + M_A) a_c; the other links' share of that push, rho V a_c on their own volumes, is left
// out here as in castor's theory (docs/physics.md §4.3).

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/hydro/body_cfd_fit.hpp"
#include "castor/hydro/current.hpp"
#include "castor/hydro/foot_coefficients.hpp"
#include "castor/hydro/hull_damping.hpp"
#include "castor/hydro/link_geometry.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene.hpp"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace castor {

// castor's own (hydro/water_loads.hpp, web_added_mass.hpp; reference/): named here for castor's
// own robot, whose code includes their headers.
namespace hydro {
struct WaterLoads;
struct WebAddedMassLoad;
}  // namespace hydro

namespace reference {
class BulletRobot;
class LaggedWebAddedMass;
class TickHooks;
}  // namespace reference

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

/// The hull's CFD fit, damping, tow force and added mass (docs/physics.md §4.2, §4.3), for the
/// link's velocity relative to the water in the hull's axes. None of them by default: a hull of
/// your own gets the beaver's CFD fit only if you give it (cfd = hydro::CfdFit{}), or its own.
struct HullWater {
  hydro::CfdFit cfd = noCfdFit();
  hydro::HullDamping damping;
  Vec3 centre_of_pressure = Vec3::Zero();  // from the link's centre of mass, hull axes, m
  Vec3 tow_force_N = Vec3::Zero();         // hull axes, at the centre of mass
  /// Added mass, diag [X_udot Y_vdot Z_wdot (kg), K_pdot M_qdot N_rdot (kg m^2)], hull axes, as
  /// castor applies it (hydro/added_mass.hpp): its rotational part and its smallest translational
  /// term are folded into the link's Bullet mass and inertia (addWater does it, and undoes it when
  /// the water goes), their weight is cancelled, and the anisotropic remainder is applied from the
  /// last step's acceleration. A remainder that is not below the link's mass with the folded part
  /// cannot be made stable and is refused. The rotational part needs the hull's axes to be the
  /// link's (R_LH the identity) to be folded.
  Vec6 added_mass = Vec6::Zero();
  bool munk_moment = false;      // the added mass's Munk wrench (docs/physics.md §4.6)
  Mat3 R_LH = Mat3::Identity();  // the hull's axes in the link's Bullet frame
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

/// What the water computed for a foot in its last call, for recording.
struct FootReport {
  Vec3 drag_N = Vec3::Zero();  // world frame
  Vec3 lift_N = Vec3::Zero();
  double sin_alpha = 0.0;  // sine of the angle of attack at the foot centre
  double area_m2 = 0.0;
  /// Angle of attack at the foot centre, [0, pi/2]; taken from the sine only when recorded.
  double alpha_rad() const;
};

/// Specs read from a scene's [feet], [limb_drag], [body] and [links] tables, matched to
/// `multibody`'s links by name: the names in `bullet_index` (URDF link name -> Bullet index, -1
/// the base) or, if it is empty, the multibody's own link names (btMultiBody::getBaseName,
/// m_linkName, as Bullet's URDF importer sets them). Each link's mass is taken from the scene's
/// URDF, so addWater checks it. The scene's geometry is in URDF link frames; it is moved to the
/// centre of mass, which needs each such link's URDF inertia to be diagonal in its link frame.
/// InputError if a link is not found, an inertia is not diagonal, or the scene asks for the webs'
/// added mass.
WaterSpecs waterSpecsFromScene(const scene::Scene& scene, const btMultiBody& multibody,
                               const std::map<std::string, int>& bullet_index = {});

/// The longest internal step `specs`' explicit hull loads are stable for on `multibody` (each
/// hull axis's damping and CFD drag at the specs' speed limits, with its lagged added mass, on its
/// link's own mass or principal inertia with the folded added mass, reference::dampingStepLimit_s),
/// with what sets it; infinity without such loads. The feet's and limb segments' drag are not in
/// it: the inertia they act on depends on the joints.
reference::StepLimit waterStepLimit(const btMultiBody& multibody, const WaterSpecs& specs);

class Water {
 public:
  /// Prefer addWater: `specs`' water on a multibody of yours in `world`, on a hook of its own.
  /// Throws InputError naming the argument at fault.
  Water(btMultiBodyDynamicsWorld& world, btMultiBody& multibody, WaterSpecs specs);
  /// castor's own robot (castor::Swimmer): the water `loads` on `robot`, which must have been built
  /// with the hull's folded added mass and the webs' counter-inertia web_counter_inertia_kgm2
  /// (BulletRobot's extra body mass and inertia); the web areas and the webs' added mass follow
  /// `gait`, which must outlive this. No hook of its own: the caller calls apply() before its
  /// joint drive, which reads wrenches_W(). Its specs have one entry per model link, in order.
  Water(btMultiBodyDynamicsWorld& world, reference::BulletRobot& robot, const hydro::WaterLoads& loads, const gait::Gait& gait,
        const Vec3& web_counter_inertia_kgm2);
  /// Removes its hook from the world and the added mass it folded into the multibody; the
  /// multibody stays yours.
  ~Water();
  Water(const Water&) = delete;
  Water& operator=(const Water&) = delete;

  /// Computes and applies the water's wrenches for a step of dt_s starting at t_s (the hook calls
  /// it). dt_s is the step the lagged added mass's acceleration will be taken over (0: none).
  void apply(double t_s, double dt_s = 0.0);
  /// The same computation without applying (benchmarks and tests).
  void compute(double t_s, double dt_s = 0.0);
  /// Last computed wrench per spec (same order as specs().links; for castor's own robot, per
  /// model link), force at the link's centre of mass and moment about it, world frame.
  const std::vector<Wrench>& wrenches_W() const { return wrench_W_; }
  /// Per foot (the specs' feet in order), what its last call computed.
  const std::vector<FootReport>& feet() const { return foot_report_; }
  /// castor's own robot: each web's added-mass load in the last call (the loads' webs in order),
  /// world frame, its moment about the web centre; empty for a multibody of yours.
  const std::vector<hydro::WebAddedMassLoad>& webAddedMass_W() const;
  /// True once a hull's CFD fit has been used beyond its fitted speed.
  bool cfdExtrapolated() const { return cfd_extrapolated_; }
  const WaterSpecs& specs() const { return specs_; }
  /// Simulated time since the water was added, s (the world's internal steps it has seen; 0 for
  /// castor's own robot's, which the swimmer's hooks count).
  double time() const;

 private:
  void build();  // everything but the checks, from specs_
  btMultiBodyDynamicsWorld& world_;
  btMultiBody& mb_;
  reference::BulletRobot* robot_ = nullptr;  // castor's own robot, whose link states it reads
  WaterSpecs specs_;
  struct Laws;  // the force laws' parameters and results per foot, limb segment and hull
  std::unique_ptr<Laws> laws_;
  std::vector<double> foot_area_m2_;    // per foot of the laws' link loads, now
  std::vector<std::size_t> foot_spec_;  // the spec of each foot of the laws' link loads
  std::vector<FootReport> foot_report_;
  struct BuoyancyTerm {
    std::size_t spec = 0;
    Vec3 r_P = Vec3::Zero();  // centre of buoyancy from the centre of mass, the link's principal frame P
    Vec3 F_W = Vec3::Zero();  // buoyancy force (constant)
  };
  std::vector<BuoyancyTerm> buoyancy_;
  bool vertical_buoyancy_ = true;                        // gravity along world z, so every buoyancy force is too
  bool steady_current_ = true;                           // specs_.current.isSteady()
  std::unique_ptr<reference::LaggedWebAddedMass> webs_;  // castor's own robot's webs
  Vec3 previous_root_v_W_ = Vec3::Zero(), previous_root_omega_W_ = Vec3::Zero();  // for the webs' lag
  double previous_dt_s_ = 0.0;  // the last call's step, over which the previous velocities changed
  bool has_previous_ = false;
  bool cfd_extrapolated_ = false;
  std::vector<RigidState> states_;  // per spec: its link's principal frame P now (the state's L is P)
  std::vector<Wrench> wrench_W_;
  struct Scratch;  // link velocities from Bullet, per step
  std::unique_ptr<Scratch> scratch_;
  struct Folded {  // a link of the user's multibody that addWater folded added mass into
    int link = -2;
    double mass_kg = 0.0;              // its mass before
    Vec3 inertia_kgm2 = Vec3::Zero();  // its principal inertia before
  };
  std::vector<Folded> folded_;
  std::unique_ptr<reference::TickHooks> hooks_;  // a multibody of yours: its own hook
};

/// Adds `specs`' water to `multibody`, which must already be in `world`. Checks every spec
/// against the multibody: link indices in range and not repeated, masses where given, volumes,
/// areas, unit normals and axes, positive segment sizes, non-negative damping, drag and added
/// mass; and the world's last fixed step, if it has taken one, against waterStepLimit.
std::unique_ptr<Water> addWater(btMultiBodyDynamicsWorld& world, btMultiBody& multibody, WaterSpecs specs);

}  // namespace castor
