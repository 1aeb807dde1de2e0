#pragma once
// The paper robot of a scene in MuJoCo (2.2.2), for BM_MuJoCoStep: the same robot, forces, drive
// and time step as the Bullet reference, so the two step rates compare like for like.
//   robot   MJCF generated from the RobotModel (bodies, inertials, hinge joints, a free joint
//           at the root), the folded added mass on the root as in BulletRobot; no geoms, so no
//           collision work, as the Bullet world has no colliders.
//   forces  castor's pure force laws (hydro::footLoad, hydro::bodyHydroLoad, buoyancy, added
//           mass) composed as castor::Water composes them, evaluated in MuJoCo's passive-force
//           callback mjcb_passive and applied with mj_applyFT.
//   drive   the reference drive's computed torque (castor's Newton-Euler feed-forward with the
//           fluid wrenches, plus PD) in the control callback mjcb_control, into motor actuators.
//   step    mj_step, semi-implicit Euler at scene.dt (Bullet's btMultiBody integrates the same way).
// MuJoCo's callbacks are global, so one MuJoCoSwimmer steps at a time (the constructor checks).

#include <string>
#include <vector>

#include "castor/dynamics/newton_euler.hpp"
#include "castor/gait/gait.hpp"
#include "castor/hydro/added_mass.hpp"
#include "castor/hydro/body_load.hpp"
#include "castor/hydro/foot_force.hpp"
#include "castor/hydro/limb_drag.hpp"
#include "castor/hydro/water_loads.hpp"
#include "castor/scene/scene.hpp"

struct mjModel_;
struct mjData_;

namespace castor::bench {

/// MJCF text of the scene's robot with `extra_root_mass_kg` and the diagonal `extra_root_inertia_L`
/// (root link axes) added to the root, as BulletRobot adds the folded added mass.
std::string robotMjcf(const scene::Scene& scene, double extra_root_mass_kg, const Vec3& extra_root_inertia_L);

class MuJoCoSwimmer {
 public:
  explicit MuJoCoSwimmer(const scene::Scene& scene);
  ~MuJoCoSwimmer();
  MuJoCoSwimmer(const MuJoCoSwimmer&) = delete;
  MuJoCoSwimmer& operator=(const MuJoCoSwimmer&) = delete;

  void step();
  double time() const;
  /// Largest |q_d - q| over every joint at the start of every step so far, rad.
  double maxTrackingError() const { return max_error_; }
  double jointPosition(int j) const;
  /// Root link frame origin, world frame.
  Vec3 rootPosition_W() const;
  int numDof() const;

 private:
  struct LinkFrame {
    Vec3 p_com_W, v_com_W, omega_W;
    Mat3 R_WL;
  };
  static void passiveCallback(const mjModel_* m, mjData_* d);
  static void controlCallback(const mjModel_* m, mjData_* d);
  void gatherLinks();
  void fluidForces();
  void driveTorques();

  const scene::Scene& scene_;
  gait::Gait gait_;
  robot::RobotModel model_;
  dynamics::NewtonEuler rnea_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::vector<int> body_;                           // MuJoCo body id per model link
  std::vector<int> qpos_adr_, dof_adr_, actuator_;  // per model joint

  // Fluid, as castor::Water composes it.
  struct Foot {
    int link;
    hydro::FootGeometry geometry_C;  // relative to the link's centre of mass, link axes
    hydro::CoefficientLaw law;
    hydro::WebSchedule web;
  };
  std::vector<Foot> feet_;
  bool body_enabled_ = false;
  hydro::BodyHydroParams body_params_;         // centre of pressure relative to the centre of mass
  Vec3 web_counter_inertia_L_ = Vec3::Zero();  // folded into the root, taken out per step
  hydro::AddedMassSplit added_mass_;
  Vec3 added_mass_trans_kg_ = Vec3::Zero();
  double body_volume_m3_ = 0.0;
  struct Buoyancy {
    int link;
    double volume_m3;
    Vec3 r_C_L;  // centre of buoyancy relative to the centre of mass, link axes
  };
  std::vector<Buoyancy> buoyancy_;
  Vec3 previous_v_com_W_ = Vec3::Zero();
  Vec3 previous_omega_W_ = Vec3::Zero();
  bool has_previous_ = false;
  struct Limb {
    int link;
    hydro::LimbSegment segment_C;  // relative to the link's centre of mass, link axes
  };
  std::vector<Limb> limbs_;
  std::vector<Foot> foot_masses_;  // webs with added mass (geometry_C as the feet's)
  bool munk_moment_ = false;
  dynamics::NewtonEuler accel_pass_;  // the webs' acceleration, as LaggedWebAddedMass finds it
  std::vector<dynamics::LinkMotion> motion_;
  Eigen::VectorXd qd_fluid_, qdd_gait_;
  std::vector<int> web_chain_joints_;  // as LaggedWebAddedMass: only their accelerations reach the webs

  std::vector<LinkFrame> links_;
  std::vector<Wrench> wrench_W_;  // per link, at the centre of mass, world frame
  Eigen::VectorXd q_, qd_, qdd_cmd_;
  double max_error_ = 0.0;
};

}  // namespace castor::bench
