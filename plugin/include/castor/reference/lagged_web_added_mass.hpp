#pragma once
// The webs' added mass in Bullet (docs/physics.md §4.6): each web's whole law
// (hydro/web_added_mass.hpp). Its velocity parts (the web opening and turning, and its moment)
// come from the present link states; its acceleration part -M_A a_r needs the web centre's
// acceleration, which Bullet's step cannot give (it solves for it), so it is the body's
// acceleration over the last step carried out to each web by the gait's joint accelerations and
// the links' present velocities (the light foot's own acceleration never feeds back); and the
// counter-inertia that keeps this lagged force stable
// (reference/web_counter_inertia.hpp), folded into the body's Bullet inertia and taken out again here
// with the body's last angular acceleration. Only for castor's own robot: it needs the robot
// model and the gait. The Bullet water (castor/reference/water.hpp) calls it each step.

#include <vector>

#include "castor/core/types.hpp"
#include "castor/dynamics/newton_euler.hpp"
#include "castor/gait/gait.hpp"
#include "castor/hydro/current.hpp"
#include "castor/hydro/water_loads.hpp"
#include "castor/hydro/web_added_mass.hpp"
#include "castor/reference/bullet_robot.hpp"

namespace castor::reference {

class LaggedWebAddedMass {
 public:
  /// webs: geometry in the URDF link frames (moved here into the robot's principal frames);
  /// counter_inertia_kgm2: the diagonal of the counter-inertia folded into the robot's body (body
  /// link axes, about its centre of mass; zero: none). `gait` must outlive this.
  /// whole_law false: -M_A a_r alone (hydro::WaterLoads::web_added_mass_whole_law).
  LaggedWebAddedMass(const BulletRobot& robot, const std::vector<hydro::WaterLoads::Foot>& webs, const gait::Gait& gait,
                     double rho_kgm3, const hydro::Current& current, const Vec3& counter_inertia_kgm2, bool whole_law = true);

  bool empty() const { return webs_.empty(); }

  /// Adds each web's force (at its link's centre of mass, with its moment) to wrench_W[model
  /// link], and the counter-inertia's moment to wrench_W[0], for the link states `states` (the
  /// robot's currentLinkStates) at t_s and the body's centre-of-mass and angular accelerations
  /// over the last step (zero on the first).
  void addLoads(double t_s, const std::vector<LinkState>& states, const Vec3& a_com_W, const Vec3& alpha_W,
                std::vector<Wrench>& wrench_W);
  /// Each web's load in the last addLoads (webs order), world frame, moment about the web centre.
  const std::vector<hydro::WebAddedMassLoad>& loads_W() const { return loads_W_; }

 private:
  const BulletRobot& robot_;
  const gait::Gait& gait_;
  double rho_kgm3_;
  hydro::Current current_;
  bool steady_current_ = true;
  struct Web {
    int link = -1;
    Vec3 centre_P = Vec3::Zero(), normal_P = Vec3::Zero();  // its link's principal frame
    hydro::WebSchedule area;
  };
  std::vector<Web> webs_;
  Vec3 counter_inertia_kgm2_ = Vec3::Zero();
  bool has_counter_inertia_ = false;
  bool whole_law_ = true;
  std::vector<hydro::WebAddedMassLoad> loads_W_;
  // The webs' acceleration: an outward acceleration pass over the link states.
  dynamics::NewtonEuler accel_pass_;
  std::vector<dynamics::LinkMotion> motion_;
  std::vector<Mat3> R_PL_;  // each link frame in its principal frame
  Eigen::VectorXd qd_, qdd_;
  // The joints between the body and a web: only their accelerations reach the webs in the
  // outward pass, so only theirs are asked of the gait (the others' stay zero).
  std::vector<int> web_chain_joints_;
};

}  // namespace castor::reference
