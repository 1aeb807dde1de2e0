#pragma once
// The hydrodynamics plugin: before every internal Bullet step it reads each link's world
// velocity from the btMultiBody, calls the pure force laws (castor/hydro/) and applies the
// resulting wrenches. Gravity is Bullet's own; the plugin adds everything the water does.
//
// In your own program use castor::addToWorld (castor/reference/swimmer.hpp), which builds the
// robot with the folded added mass this plugin assumes and hooks the plugin in before the drive;
// for a btMultiBody of your own, castor::addWater (castor/reference/water.hpp).

#include <cmath>
#include <functional>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/hydro/added_mass.hpp"
#include "castor/hydro/body_load.hpp"
#include "castor/hydro/current.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/limb_drag.hpp"
#include "castor/hydro/link_loads.hpp"
#include "castor/dynamics/newton_euler.hpp"
#include "castor/gait/gait.hpp"
#include "castor/reference/bullet_robot.hpp"

namespace castor::reference {

struct HydroConfig {
  double density_kgm3 = 1000.0;
  Vec3 gravity_W = Vec3(0, 0, -9.81);  // must equal the world's gravity (buoyancy opposes it)
  hydro::Current current;

  struct Foot {
    int link = -1;                   // model link index
    hydro::FootGeometry geometry_L;  // URDF link frame, origin at the link frame
    hydro::CoefficientLaw law;
    std::function<double(double t_s)> area_m2;  // web area schedule
  };
  std::vector<Foot> feet;

  /// Limb segments' cross-flow drag (hydro/limb_drag.hpp).
  struct Limb {
    int link = -1;
    hydro::LimbSegment segment_L;  // URDF link frame
  };
  std::vector<Limb> limbs;

  /// Webs with added mass (hydro/foot_added_mass.hpp), each a `feet`-like web; their acceleration
  /// is the body's, lagged one step, carried out to the web by the gait's joint accelerations
  /// (`gait`, which must outlive the plugin), so the light foot's own acceleration never feeds back.
  std::vector<Foot> foot_masses;
  const gait::Gait* gait = nullptr;  // needed when foot_masses is not empty
  /// The counter-inertia that keeps the webs' lagged added mass stable
  /// (hydro/web_counter_inertia.hpp): folded into the body's Bullet inertia like the added
  /// mass's folded part, and taken out again each step from the body's last angular acceleration.
  /// Body link axes, about its centre of mass, kg m^2; zero: none.
  Vec3 web_counter_inertia_kgm2 = Vec3::Zero();

  bool munk_moment = false;  // the hull's Munk wrench from added_mass_trans_kg

  bool body_enabled = false;  // CFD fit and hull damping on the root link
  hydro::CfdFit cfd;
  hydro::HullDamping damping;
  Vec3 centre_of_pressure_L = Vec3::Zero();  // root link frame
  Vec3 tow_force_B = Vec3::Zero();           // at the centre of mass, body axes

  /// Added mass of the body. folded_* must match what BulletRobot was built with.
  hydro::AddedMassSplit added_mass;
  /// What the BulletRobot's body must carry beyond the URDF's inertia (the extra_body_inertia_L
  /// of BulletRobot): the added mass's folded inertia and the webs' counter-inertia.
  Mat3 foldedBodyInertia_L() const {
    return Mat3(added_mass.folded_inertia_kgm2.asDiagonal()) + Mat3(web_counter_inertia_kgm2.asDiagonal());
  }
  Vec3 added_mass_trans_kg = Vec3::Zero();  // full translational added mass, for the current's acceleration

  struct Buoyancy {
    int link = -1;
    double volume_m3 = 0.0;
    Vec3 centre_L = Vec3::Zero();  // centre of buoyancy, link frame
  };
  std::vector<Buoyancy> buoyancy;
};

/// What the plugin computed in its last call, for recording.
struct FootReport {
  Vec3 drag_N = Vec3::Zero();  // world frame
  Vec3 lift_N = Vec3::Zero();
  double sin_alpha = 0.0;  // sine of the angle of attack at the foot centre
  double area_m2 = 0.0;
  /// Angle of attack at the foot centre, [0, pi/2]; taken from the sine only when recorded.
  double alpha_rad() const { return std::asin(sin_alpha); }
};

/// Checks `config` against `robot` (link indices, web-area schedules, unit normals, density, and
/// that the robot carries the folded added mass the config assumes: a robot built without it
/// would have its missing weight cancelled and rise). InputError naming the field otherwise.
void checkHydroConfig(const BulletRobot& robot, const HydroConfig& config);

class HydroPlugin {
 public:
  /// Throws InputError if checkHydroConfig(robot, config) does.
  HydroPlugin(BulletRobot& robot, HydroConfig config);

  /// Gathers state, computes every hydrodynamic wrench and applies it; t_s is the step's start.
  void apply(double t_s, double dt_s);
  /// Same computation without applying (benchmarks and tests).
  void compute(double t_s, double dt_s);

  /// Last computed wrench per link, force at the link's centre of mass and moment about it,
  /// world frame (what the joint drive's feed-forward needs).
  const std::vector<Wrench>& linkWrenches_W() const { return wrench_W_; }
  const std::vector<FootReport>& feet() const { return foot_report_; }
  /// True once the CFD fit has been used beyond its fitted speed.
  bool cfdExtrapolated() const { return cfd_extrapolated_; }

 private:
  BulletRobot& robot_;
  HydroConfig cfg_;
  hydro::HullLoadParams hull_;               // centre of pressure relative to the centre of mass
  hydro::LinkLoads limb_loads_;              // feet and limbs in their principal frames
  std::vector<double> foot_area_m2_;         // per foot, this step's web area
  std::vector<hydro::FootLoad> foot_loads_;  // per foot, this step's drag and lift
  std::vector<hydro::FootGeometry> foot_mass_geometry_P_;
  // The webs' acceleration: an outward acceleration pass over the link states.
  dynamics::NewtonEuler accel_pass_;
  std::vector<dynamics::LinkMotion> motion_;
  std::vector<Mat3> R_PL_;  // each link frame in its principal frame
  Eigen::VectorXd qd_, qdd_;
  Vec3 previous_omega_W_ = Vec3::Zero();
  struct BuoyancyTerm {
    std::size_t link = 0;
    Vec3 r_P = Vec3::Zero();  // centre of buoyancy relative to the centre of mass, principal axes
    Vec3 F_W = Vec3::Zero();  // buoyancy force (constant)
  };
  std::vector<BuoyancyTerm> buoyancy_;
  bool steady_current_ = true;                  // cfg_.current.isSteady()
  bool added_mass_active_ = false;              // any added-mass term is non-zero
  Vec3 folded_weight_cancel_W_ = Vec3::Zero();  // -(folded added mass) g: that mass has no weight
  bool vertical_buoyancy_ = true;               // gravity along world z, so every buoyancy force is too
  bool body_axes_principal_ = false;            // R_PB_ is the identity
  Mat3 R_PB_;                                   // body axes in the base principal frame
  std::vector<Wrench> wrench_W_;
  std::vector<FootReport> foot_report_;
  bool cfd_extrapolated_ = false;
  Vec3 previous_v_com_W_ = Vec3::Zero();
  double previous_dt_s_ = 0.0;  // the last call's step, over which previous_v_com_W_ changed
  bool has_previous_ = false;
  bool has_counter_inertia_ = false;
};

}  // namespace castor::reference
